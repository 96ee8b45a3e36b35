#!/usr/bin/env bash
# Paper Fig. 4: one active spheroid of radius 3, 3.78, 4.77 or 6, solid- and fluid-like, with its
# voided and passive controls:
# (a,b) G(gamma); (c) G(0.01) against |sigma| with the alpha fit; (d) |sigma|/phi^(2/3) against
# xi_p = L - 2R; (e) pre-shear tension against distance from the surface; (f) F_L against gamma.
# Usage: jobs/fig4-radius.sh [--quick] [-m M] [-n N] [--runs DIR] [--out DIR] [--gamma-max G]; see jobs/lib/ensemble.sh.
. "$(dirname "$0")/lib/ensemble.sh"
matched_controls 1xR3 1xR3.78 1xR4.77 1xR6
analyse
