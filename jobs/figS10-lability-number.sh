#!/usr/bin/env bash
# Paper Fig. S10: linker-update activity against gamma for 1, 2, 4 and 8 solid- or fluid-like
# R = 3 spheroids.
# Usage: jobs/figS10-lability-number.sh [--quick] [-m M] [-n N] [--runs DIR] [--out DIR] [--gamma-max G]; see jobs/lib/ensemble.sh.
. "$(dirname "$0")/lib/ensemble.sh"
for state in solid fluid; do
  for geometry in 1xR3 2xR3 4xR3 8xR3; do spheroids "$state" active "$geometry"; done
done
analyse
