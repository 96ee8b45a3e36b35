#!/usr/bin/env bash
# Paper Fig. S6: pre-shear tension and buckled bonds around one solid- or fluid-like spheroid
# of radius 3, 3.78, 4.77 or 6, with R_b (75th-percentile distance of the buckled bonds).
# Usage: jobs/figS6-pretension-single.sh [--quick] [-m M] [-n N] [--runs DIR] [--out DIR] [--gamma-max G]; see jobs/lib/ensemble.sh.
. "$(dirname "$0")/lib/ensemble.sh"
for state in solid fluid; do
  for geometry in 1xR3 1xR3.78 1xR4.77 1xR6; do spheroids "$state" active "$geometry"; done
done
analyse
