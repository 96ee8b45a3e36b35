#!/usr/bin/env bash
# Paper Fig. 3: one R = 4.77 spheroid. (a) small-strain G(gamma) of the intact and voided
# networks, passive and active (three rest-length targets) solid- and fluid-like spheroids;
# (b) G(0.01) against |sigma| with the fit G_pass + C|sigma|^alpha; (c) pre-shear tension
# against distance from the spheroid surface; (d) the turnover fit ln(dG/|sigma|^1.4) = a - lambda chi_L.
# Usage: jobs/fig3-single-spheroid.sh [--quick] [-m M] [-n N] [--runs DIR] [--out DIR] [--gamma-max G]; see jobs/lib/ensemble.sh.
. "$(dirname "$0")/lib/ensemble.sh"
intact 1xR4.77
voided 1xR4.77
for state in solid fluid; do
  spheroids "$state" passive 1xR4.77
  spheroids "$state" active 1xR4.77
  spheroids "$state" active 1xR4.77 aim0.1 -linker_aim_length 0.1
  spheroids "$state" active 1xR4.77 aim0.02 -linker_aim_length 0.02
done
analyse
