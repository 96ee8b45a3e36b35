#!/usr/bin/env bash
# Paper Fig. 5: 1, 2, 4 or 8 active R = 3 spheroids, solid- and fluid-like, with their voided and
# passive controls: (a,b) G(gamma);
# (c) G(0.01) against |sigma| with the alpha fit; (d) |sigma| against phi with the beta fits and
# the additivity ratio E_sigma; (e) pre-shear tension against distance; (f) F_L against gamma.
# Usage: jobs/fig5-multiple.sh [--quick] [-m M] [-n N] [--runs DIR] [--out DIR] [--gamma-max G]; see jobs/lib/ensemble.sh.
. "$(dirname "$0")/lib/ensemble.sh"
# The matched controls of every geometry: realisation i of voided, passive and active shares its
# network, so G - G_pass is formed per realisation (analysis/laws.py).
for geometry in 1xR3 2xR3 4xR3 8xR3; do
  voided "$geometry"
  for state in solid fluid; do
    spheroids "$state" passive "$geometry"
    spheroids "$state" active "$geometry"
  done
done
analyse
