#!/usr/bin/env bash
# Paper Fig. 1: eight solid-like R = 3 spheroids with active linkers at 0 and at the largest
# strain: ParaView files (XDMF + HDF5: fibers coloured by axial force, cells, linkers) and a
# matplotlib rendering.
# Usage: jobs/fig1-deformation.sh [--quick] [-m M] [-n N] [--runs DIR] [--out DIR] [--gamma-max G]; see jobs/lib/ensemble.sh.
. "$(dirname "$0")/lib/ensemble.sh"
spheroids solid active 8xR3
analyse
