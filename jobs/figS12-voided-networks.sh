#!/usr/bin/env bash
# Paper Fig. S12: (a) G(gamma) of networks with 1, 2, 4 or 8 voids of radius 3; (b,c) the ratio
# G_spheroid/G_void for solid- and fluid-like spheroids in the same cavities.
# Usage: jobs/figS12-voided-networks.sh [--quick] [-m M] [-n N] [--runs DIR] [--out DIR] [--gamma-max G]; see jobs/lib/ensemble.sh.
. "$(dirname "$0")/lib/ensemble.sh"
for geometry in 1xR3 2xR3 4xR3 8xR3; do
  voided "$geometry"
  for state in solid fluid; do spheroids "$state" active "$geometry"; done
done
analyse
