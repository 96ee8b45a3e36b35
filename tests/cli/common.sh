# Shared set-up of the command-line tests: $RUN is the executable, $WORK a fresh directory.
set -u
RUN=${SPHEROFIBER_RUN:?set SPHEROFIBER_RUN to the spherofiber-run executable}
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
# A small, fast scene: 12^3 box, shear to gamma = 0.02.
SMALL="-box_side 12 -shear_gamma_max 0.02 -progress 0"
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
finish() { if [ "$failures" -eq 0 ]; then echo "all checks passed"; exit 0; else echo "$failures check(s) failed"; exit 1; fi; }
