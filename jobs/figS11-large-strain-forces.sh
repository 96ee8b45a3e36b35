#!/usr/bin/env bash
# Paper Fig. S11: (a) fiber tension T_FB against gamma for the intact network, the eight-void
# reference and eight solid- or fluid-like R = 3 spheroids; (b) their linker force F_L.
# Usage: jobs/figS11-large-strain-forces.sh [--quick] [-m M] [-n N] [--runs DIR] [--out DIR] [--gamma-max G]; see jobs/lib/ensemble.sh.
. "$(dirname "$0")/lib/ensemble.sh"
eight_spheroids
analyse
