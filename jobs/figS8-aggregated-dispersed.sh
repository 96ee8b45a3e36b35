#!/usr/bin/env bash
# Paper Fig. S8: G(gamma) of solid-like spheroids at equal total volume, dispersed (2, 4, 8
# x R = 3) against aggregated (one of R = 3.78, 4.77, 6).
# Usage: jobs/figS8-aggregated-dispersed.sh [--quick] [-m M] [-n N] [--runs DIR] [--out DIR] [--gamma-max G]; see jobs/lib/ensemble.sh.
. "$(dirname "$0")/lib/ensemble.sh"
for geometry in 2xR3 1xR3.78 4xR3 1xR4.77 8xR3 1xR6; do spheroids solid active "$geometry"; done
analyse
