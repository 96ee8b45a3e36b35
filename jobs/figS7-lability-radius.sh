#!/usr/bin/env bash
# Paper Fig. S7: linker-update activity (new assignments per logged interval, and the cumulative
# N_new) against gamma for solid- and fluid-like spheroids of radius 3, 3.78, 4.77 and 6.
# Usage: jobs/figS7-lability-radius.sh [--quick] [-m M] [-n N] [--runs DIR] [--out DIR] [--gamma-max G]; see jobs/lib/ensemble.sh.
. "$(dirname "$0")/lib/ensemble.sh"
for state in solid fluid; do
  for geometry in 1xR3 1xR3.78 1xR4.77 1xR6; do spheroids "$state" active "$geometry"; done
done
analyse
