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

# A realisation that fails at run time does not stop the others: realisation 1's disk is full
# (the write-failing shim, tests/fault_shim.c), so it fails; 0 and 2 finish on both ranks and the
# failure is named.
mkdir -p "$WORK/fail"
LD_PRELOAD="${SF_FAULT_SHIM:?set SF_FAULT_SHIM to the fault shim library}" SF_FAULT_WRITE_BUDGET=0 SF_FAULT_MATCH=run-r0001 \
  mpiexec -n 2 -x LD_PRELOAD -x SF_FAULT_WRITE_BUDGET -x SF_FAULT_MATCH "$RUN" $SMALL -realizations 3 -output "$WORK/fail/run.h5" \
  >"$WORK/fail.log" 2>&1 && fail "an ensemble with a failed realisation exited with status 0"
grep -q "realisation(s) 1 failed" "$WORK/fail.log" || { fail "the failed realisation is not named"; tail -5 "$WORK/fail.log"; }
for r in 0000 0002; do
  $COMPARE "$WORK/n1/run-r$r.h5" "$WORK/fail/run-r$r.h5" || fail "realisation $r did not finish next to a failed one"
done
[ ! -e "$WORK/fail/run-r0001.h5" ] || fail "the failed realisation left a file"

# A file of another seed among the outputs is bad input: refused on every rank before any work.
mkdir -p "$WORK/seed"
"$RUN" $SMALL -seed 99 -output "$WORK/seed/other.h5" >/dev/null || fail "run with seed 99 failed"
mv "$WORK/seed/other.h5" "$WORK/seed/run-r0001.h5"
refused_sum=$(md5sum "$WORK/seed/run-r0001.h5")
mpiexec -n 2 "$RUN" $SMALL -realizations 3 -output "$WORK/seed/run.h5" >"$WORK/seed.log" 2>&1 && fail "an ensemble with another seed's file exited with status 0"
grep -q "belongs to a different seed" "$WORK/seed.log" || { fail "the other seed's file is not named"; tail -5 "$WORK/seed.log"; }
[ ! -e "$WORK/seed/run-r0000.h5" ] && [ ! -e "$WORK/seed/run-r0002.h5" ] || fail "work started next to another seed's file"
[ "$(md5sum "$WORK/seed/run-r0001.h5")" = "$refused_sum" ] || fail "the refused file was changed"
finish
