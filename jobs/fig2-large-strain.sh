#!/usr/bin/env bash
# Paper Fig. 2: G(gamma) to large strain for the intact network, the eight-void reference and
# eight solid- or fluid-like R = 3 spheroids with active linkers; sigma(0) in the legend.
# Usage: jobs/fig2-large-strain.sh [--quick] [-m M] [-n N] [--runs DIR] [--out DIR] [--gamma-max G]; see jobs/lib/ensemble.sh.
. "$(dirname "$0")/lib/ensemble.sh"
eight_spheroids
analyse
