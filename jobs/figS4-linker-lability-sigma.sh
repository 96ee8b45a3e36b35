#!/usr/bin/env bash
# Paper Fig. S4: linker force F_L and linker-update activity A_L against gamma for the
# solid- and fluid-like R = 4.77 prestress scan.
# Usage: jobs/figS4-linker-lability-sigma.sh [--quick] [-m M] [-n N] [--runs DIR] [--out DIR] [--gamma-max G]; see jobs/lib/ensemble.sh.
. "$(dirname "$0")/lib/ensemble.sh"
for state in solid fluid; do
  spheroids "$state" active 1xR4.77
  spheroids "$state" active 1xR4.77 aim0.1 -linker_aim_length 0.1
  spheroids "$state" active 1xR4.77 aim0.02 -linker_aim_length 0.02
done
analyse
