#!/usr/bin/env bash
# Paper Fig. 5: 1, 2, 4 or 8 active R = 3 spheroids, solid- and fluid-like, with their voided and
# passive controls: (a,b) G(gamma);
# (c) G(0.01) against |sigma| with the alpha fit; (d) |sigma| against phi with the beta fits and
# the additivity ratio E_sigma; (e) pre-shear tension against distance; (f) F_L against gamma.
# Usage: jobs/fig5-multiple.sh [--quick] [-m M] [-n N] [--runs DIR] [--out DIR] [--gamma-max G]; see jobs/lib/ensemble.sh.
. "$(dirname "$0")/lib/ensemble.sh"
matched_controls 1xR3 2xR3 4xR3 8xR3
analyse
