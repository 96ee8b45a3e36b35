#!/usr/bin/env bash
# Paper Fig. S2: pre-shear fiber tension and buckled bonds (theta < 150 deg) around a
# solid-like R = 4.77 spheroid, passive and at three active prestress levels; R_b is the
# 75th-percentile distance of the buckled bonds from the spheroid centre.
# Usage: jobs/figS2-prestress-snapshots.sh [--quick] [-m M] [-n N] [--runs DIR] [--out DIR] [--gamma-max G]; see jobs/lib/ensemble.sh.
. "$(dirname "$0")/lib/ensemble.sh"
spheroids solid passive 1xR4.77
spheroids solid active 1xR4.77
spheroids solid active 1xR4.77 aim0.1 -linker_aim_length 0.1
spheroids solid active 1xR4.77 aim0.02 -linker_aim_length 0.02
analyse
