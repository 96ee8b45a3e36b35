#!/usr/bin/env bash
# An ensemble gives the same numbers whether its realisations run on one rank or on two.
. "$(dirname "$0")/common.sh"
COMPARE="/usr/bin/python3 $(dirname "$0")/compare_runs.py"
mkdir -p "$WORK/n1" "$WORK/n2"
mpiexec -n 1 "$RUN" $SMALL -realizations 3 -output "$WORK/n1/run.h5" || fail "mpiexec -n 1 failed"
mpiexec -n 2 "$RUN" $SMALL -realizations 3 -output "$WORK/n2/run.h5" || fail "mpiexec -n 2 failed"
for r in 0000 0001 0002; do
  $COMPARE "$WORK/n1/run-r$r.h5" "$WORK/n2/run-r$r.h5" || fail "realisation $r differs between 1 and 2 ranks"
done
$COMPARE "$WORK/n1/run-r0000.h5" "$WORK/n1/run-r0001.h5" >/dev/null 2>&1 && fail "two realisations are identical"
finish
