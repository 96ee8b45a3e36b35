#!/usr/bin/env bash
# Paper Fig. S5: maximum cellular shear stress tau_max and cell-shape anisotropy Delta by cell
# layer (1 = outermost) at gamma = 0, solid- and fluid-like R = 4.77 spheroids (intermediate prestress).
# Usage: jobs/figS5-cell-layers.sh [--quick] [-m M] [-n N] [--runs DIR] [--out DIR] [--gamma-max G]; see jobs/lib/ensemble.sh.
. "$(dirname "$0")/lib/ensemble.sh"
for state in solid fluid; do spheroids "$state" active 1xR4.77 aim0.1 -linker_aim_length 0.1; done
analyse
