#!/usr/bin/env bash
# Faults a run must survive without losing or mixing data. A write-failing shim (LD_PRELOAD
# $SF_FAULT_SHIM, tests/fault_shim.c) stands in for a full or failing disk at several points of a
# run; damaged files and changed options are put in front of a resume. Each case asserts the exit
# status, the message, and that the previous good file is byte for byte unchanged.
. "$(dirname "$0")/common.sh"
SHIM=${SF_FAULT_SHIM:?set SF_FAULT_SHIM to the fault shim library}
COMPARE="/usr/bin/python3 $(dirname "$0")/compare_runs.py"
SCENE="$SMALL -seed 3 -network_kb 0.001"

digest() { sha256sum "$1" | cut -d' ' -f1; }
ok() { echo "ok: $*"; }
# expect_failure NAME MESSAGE FILE DIGEST COMMAND...: non-zero exit, MESSAGE in the output, FILE
# (if DIGEST is given) unchanged and no temporary left beside it.
expect_failure() {
  local name=$1 message=$2 file=$3 before=$4 before_failures=$failures
  shift 4
  "$@" >"$WORK/$name.log" 2>&1
  local status=$?
  [ "$status" -ne 0 ] || fail "$name: exit status 0"
  [ "$status" -ne 139 ] && [ "$status" -ne 134 ] || fail "$name: crashed (status $status)"
  grep -qF -- "$message" "$WORK/$name.log" || { fail "$name: message lacks '$message'"; tail -3 "$WORK/$name.log"; }
  if [ -n "$before" ]; then
    [ "$(digest "$file")" = "$before" ] || fail "$name: $file changed"
  else
    [ ! -e "$file" ] || fail "$name: $file was written"
  fi
  [ ! -e "$file.tmp" ] || fail "$name: $file.tmp left behind"
  [ "$failures" -eq "$before_failures" ] && ok "$name -> $(grep -m1 -F -- "$message" "$WORK/$name.log" | cut -c1-150)"
}

"$RUN" $SCENE -output "$WORK/reference.h5" || fail "reference run failed"
size=$(stat -c %s "$WORK/reference.h5")

# --- A full or failing disk -------------------------------------------------------------
expect_failure enospc_first "No space left on device" "$WORK/a.h5" "" \
  env LD_PRELOAD="$SHIM" SF_FAULT_WRITE_BUDGET=0 "$RUN" $SCENE -output "$WORK/a.h5"
expect_failure eio_first "Input/output error" "$WORK/b.h5" "" \
  env LD_PRELOAD="$SHIM" SF_FAULT_WRITE_BUDGET=1000 SF_FAULT_ERRNO=EIO "$RUN" $SCENE -output "$WORK/b.h5"
expect_failure fsync "cannot sync" "$WORK/c.h5" "" \
  env LD_PRELOAD="$SHIM" SF_FAULT_FSYNC=1 SF_FAULT_ERRNO=EIO "$RUN" $SCENE -output "$WORK/c.h5"
expect_failure rename "Permission denied" "$WORK/d.h5" "" \
  env LD_PRELOAD="$SHIM" SF_FAULT_RENAME=1 "$RUN" $SCENE -output "$WORK/d.h5"

# The disk fills up in the middle of the run (budget: two and a half files): the file keeps
# the last step written, and the run resumed on a disk with room ends as an uninterrupted one.
env LD_PRELOAD="$SHIM" SF_FAULT_WRITE_BUDGET=$((size * 5 / 2)) "$RUN" $SCENE -output "$WORK/mid.h5" >"$WORK/mid.log" 2>&1
status=$?
[ "$status" -eq 1 ] || fail "full disk mid-run: exit status $status, expected 1"
grep -q "No space left on device" "$WORK/mid.log" || fail "full disk mid-run: no ENOSPC message"
/usr/bin/python3 -c "import h5py,sys; f=h5py.File(sys.argv[1]); assert f.attrs['complete'] == 0 and len(f['steps/gamma']) >= 1" \
  "$WORK/mid.h5" || fail "full disk mid-run: the last good file is not readable and unfinished"
[ ! -e "$WORK/mid.h5.tmp" ] || fail "full disk mid-run: temporary left behind"
"$RUN" $SCENE -output "$WORK/mid.h5" >"$WORK/mid-resume.log" 2>&1 || fail "resume after a full disk failed"
$COMPARE "$WORK/reference.h5" "$WORK/mid.h5" || fail "resume after a full disk differs from the uninterrupted run"
ok "full disk mid-run: last good file kept, resumed bit-identically"

# A finished file extended to a larger strain on a full disk keeps its content.
"$RUN" $SCENE -shear_gamma_max 0.01 -output "$WORK/short.h5" || fail "short run failed"
short=$(digest "$WORK/short.h5")
expect_failure enospc_extend "No space left on device" "$WORK/short.h5" "$short" \
  env LD_PRELOAD="$SHIM" SF_FAULT_WRITE_BUDGET=0 "$RUN" $SCENE -output "$WORK/short.h5"
# Extended on a good disk, it ends as the uninterrupted run to the larger strain.
"$RUN" $SCENE -output "$WORK/short.h5" >"$WORK/extend.log" 2>&1 || fail "extending a finished run failed"
$COMPARE "$WORK/reference.h5" "$WORK/short.h5" || fail "an extended run differs from the uninterrupted one"
ok "a finished run extended to a larger -shear_gamma_max equals the uninterrupted run"

# --- Damaged files in front of a resume ---------------------------------------------------
"$RUN" $SCENE -output "$WORK/killed.h5" -abort_after_step 1 >/dev/null 2>&1
cp "$WORK/killed.h5" "$WORK/truncated.h5"
truncate -s $(($(stat -c %s "$WORK/killed.h5") / 2)) "$WORK/truncated.h5"
expect_failure truncated "cannot be resumed" "$WORK/truncated.h5" "$(digest "$WORK/truncated.h5")" \
  "$RUN" $SCENE -output "$WORK/truncated.h5"
cp "$WORK/killed.h5" "$WORK/flipped.h5"
offset=$(/usr/bin/python3 -c "import h5py,sys; d=h5py.File(sys.argv[1])['configuration/latest']; print(d.id.get_chunk_info(0).byte_offset + 100)" "$WORK/flipped.h5")
/usr/bin/python3 -c "
import sys
with open(sys.argv[1], 'r+b') as f:
    f.seek(int(sys.argv[2])); b = f.read(1); f.seek(int(sys.argv[2])); f.write(bytes([b[0] ^ 0x10]))" "$WORK/flipped.h5" "$offset"
expect_failure bit_flip "cannot be resumed" "$WORK/flipped.h5" "$(digest "$WORK/flipped.h5")" "$RUN" $SCENE -output "$WORK/flipped.h5"

# --- Resume with changed options: an error naming the option and both values -------------
killed=$(digest "$WORK/killed.h5")
expect_failure changed_kb "-network_kb is 0.002 in this run but 0.001" "$WORK/killed.h5" "$killed" \
  "$RUN" $SCENE -network_kb 0.002 -output "$WORK/killed.h5"
expect_failure changed_solver "-tao_type is lmvm in this run but (not set: the default)" "$WORK/killed.h5" "$killed" \
  "$RUN" $SCENE -tao_type lmvm -output "$WORK/killed.h5"
expect_failure changed_dgamma "-shear_dgamma is 0.01 in this run" "$WORK/killed.h5" "$killed" \
  "$RUN" $SCENE -shear_dgamma 0.01 -output "$WORK/killed.h5"
expect_failure changed_construction "-network_construction is literal in this run but (not set: the default)" "$WORK/killed.h5" "$killed" \
  "$RUN" $SCENE -network_construction literal -output "$WORK/killed.h5"
expect_failure changed_seed "belongs to a different seed" "$WORK/killed.h5" "$killed" \
  "$RUN" $SMALL -seed 4 -output "$WORK/killed.h5"
reference=$(digest "$WORK/reference.h5")
expect_failure finished_changed "-network_ks is 5 in this run but (not set: the default)" "$WORK/reference.h5" "$reference" \
  "$RUN" $SCENE -network_ks 5 -output "$WORK/reference.h5"
# A file written with other options than these, with the options attribute itself unchanged
# (here: a network of another construction put in by hand), is caught by the stored network.
"$RUN" $SCENE -network_construction literal -output "$WORK/literal.h5" -abort_after_step 1 >/dev/null 2>&1
/usr/bin/python3 -c "
import h5py, sys
a, b = h5py.File(sys.argv[1], 'r+'), h5py.File(sys.argv[2], 'r')
a.attrs['options'] = b.attrs['options']" "$WORK/literal.h5" "$WORK/killed.h5"
expect_failure other_network "is not the one these options build" "$WORK/literal.h5" "$(digest "$WORK/literal.h5")" \
  "$RUN" $SCENE -output "$WORK/literal.h5"
"$RUN" $SCENE -output "$WORK/killed.h5" >"$WORK/same.log" 2>&1 || fail "resume with the same options failed"
$COMPARE "$WORK/reference.h5" "$WORK/killed.h5" || fail "resume with the same options differs from the uninterrupted run"
ok "resume with the same options ends as the uninterrupted run"

# --- A run whose state overflows fails, and leaves no finished file ------------------------
expect_failure nonfinite "non-finite gradient norm during shear step 1" "$WORK/nan.h5" "" \
  "$RUN" $SCENE -network_ks 1e308 -output "$WORK/nan.h5"
finish
