#!/usr/bin/env bash
# Paper Fig. S1: mean fiber translation in the yz plane at gamma = 0.03 (quick: 0.01) for the
# voided network and a solid-like R = 4.77 spheroid with passive or active linkers.
# Usage: jobs/figS1-translation-maps.sh [--quick] [-m M] [-n N] [--runs DIR] [--out DIR] [--gamma-max G]; see jobs/lib/ensemble.sh.
. "$(dirname "$0")/lib/ensemble.sh"
voided 1xR4.77
spheroids solid passive 1xR4.77
spheroids solid active 1xR4.77
analyse
