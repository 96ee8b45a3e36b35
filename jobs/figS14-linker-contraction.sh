#!/usr/bin/env bash
# Paper Fig. S14: the contraction protocol (1x, 2x slow q = 0.995, 4x slow q = 0.9975):
# (a) G(gamma) of the intact, eight-void and eight solid- or fluid-like R = 3 spheroid networks;
# (b) linker force at small strain. jobs/reproduction-report.sh --gamma-max runs it both to that
# strain and to gamma = 0.5 (panel (a) to large strain).
# Usage: jobs/figS14-linker-contraction.sh [--quick] [-m M] [-n N] [--runs DIR] [--out DIR] [--gamma-max G]; see jobs/lib/ensemble.sh.
. "$(dirname "$0")/lib/ensemble.sh"
eight_spheroids
for state in solid fluid; do
  spheroids "$state" active 8xR3 slow2x -options_file options/linkers-slow2x.opts
  spheroids "$state" active 8xR3 slow4x -options_file options/linkers-slow4x.opts
done
analyse
