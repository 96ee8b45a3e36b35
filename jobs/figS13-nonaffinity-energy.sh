#!/usr/bin/env bash
# Paper Fig. S13: nonaffinity U_NA, stretching and bending energy against gamma for the intact
# network and 1, 2, 4 or 8 solid- or fluid-like R = 3 spheroids.
# Usage: jobs/figS13-nonaffinity-energy.sh [--quick] [-m M] [-n N] [--runs DIR] [--out DIR] [--gamma-max G]; see jobs/lib/ensemble.sh.
. "$(dirname "$0")/lib/ensemble.sh"
intact 8xR3
for state in solid fluid; do
  for geometry in 1xR3 2xR3 4xR3 8xR3; do spheroids "$state" active "$geometry"; done
done
analyse
