#!/usr/bin/env bash
# A run killed after a step resumes from its own output and gives exactly the numbers of an
# uninterrupted run; a finished file is skipped; the same seed reproduces the same numbers.
. "$(dirname "$0")/common.sh"
COMPARE="/usr/bin/python3 $(dirname "$0")/compare_runs.py"

"$RUN" $SMALL -output "$WORK/full.h5" -seed 5 || fail "uninterrupted run failed"
"$RUN" $SMALL -output "$WORK/again.h5" -seed 5 || fail "repeated run failed"
$COMPARE "$WORK/full.h5" "$WORK/again.h5" || fail "same seed, different numbers"

"$RUN" $SMALL -output "$WORK/killed.h5" -seed 5 -abort_after_step 2
[ $? -ne 0 ] || fail "the simulated kill did not end the process with an error status"
/usr/bin/python3 -c "import h5py,sys; f=h5py.File(sys.argv[1]); assert f.attrs['complete']==0 and len(f['steps/gamma'])==3" "$WORK/killed.h5" \
  || fail "killed run did not leave 3 finished steps in an unfinished file"
"$RUN" $SMALL -output "$WORK/killed.h5" -seed 5 >"$WORK/resume.log" 2>&1 || fail "resumed run failed"
$COMPARE "$WORK/full.h5" "$WORK/killed.h5" || fail "resumed run differs from the uninterrupted one"
# Every run file names the build that computed it; a file resumed by another build names both,
# and one written before files recorded it says so.
BUILD=$("$RUN" -help 2>/dev/null | sed -n 's/^spherofiber-run built from //p')
[ -n "$BUILD" ] || fail "-help does not name the build"
builds() { /usr/bin/python3 -c "import h5py,sys; print(h5py.File(sys.argv[1]).attrs['builds'].decode())" "$1"; }
[ "$(builds "$WORK/killed.h5")" = "$BUILD" ] || fail "a run resumed by its own build records '$(builds "$WORK/killed.h5")', not '$BUILD'"
# The CPU time a file records is every session's: a resumed file adds its own to the first
# session's; a file from before files recorded it stays unknown (NaN) rather than undercounted.
cpu() { /usr/bin/python3 -c "import h5py,sys; print(h5py.File(sys.argv[1]).attrs['cpu_seconds'])" "$1"; }
for older in an-older-build unrecorded; do
  "$RUN" $SMALL -output "$WORK/$older.h5" -seed 5 -abort_after_step 1
  first=$(cpu "$WORK/$older.h5")
  /usr/bin/python3 -c "
import h5py, sys
f = h5py.File(sys.argv[1], 'r+')
if sys.argv[2] == 'unrecorded': del f.attrs['builds'], f.attrs['cpu_seconds']
else: f.attrs['builds'] = sys.argv[2]" "$WORK/$older.h5" "$older"
  "$RUN" $SMALL -output "$WORK/$older.h5" -seed 5 || fail "resuming a file of $older failed"
  [ "$(builds "$WORK/$older.h5")" = "$older,$BUILD" ] || fail "a file of $older resumed records '$(builds "$WORK/$older.h5")'"
  /usr/bin/python3 -c "
import math, sys
first, total, older = float(sys.argv[1]), float(sys.argv[2]), sys.argv[3]
assert first > 0 and math.isfinite(first), first
assert math.isnan(total) if older == 'unrecorded' else total > first, (first, total)" "$first" "$(cpu "$WORK/$older.h5")" "$older" \
    || fail "the CPU time of a file of $older: $first s in the first session, $(cpu "$WORK/$older.h5") s after resuming"
done

"$RUN" $SMALL -output "$WORK/full.h5" -seed 5 >"$WORK/skip.log" 2>&1 || fail "rerun of a finished file failed"
grep -q "already complete" "$WORK/skip.log" || fail "a finished file was not skipped"

# -skip_realizations runs the rest of the range, which are the realisations a full run gives;
# -print_options writes nothing and prints options with the options hash the run files get.
"$RUN" $SMALL -output "$WORK/range.h5" -seed 5 -realizations 3 -skip_realizations 0,2 >"$WORK/range.log" 2>&1 || fail "run skipping realisations failed"
[ "$(cd "$WORK" && ls range*.h5)" = range-r0001.h5 ] || fail "-skip_realizations 0,2 of 3 wrote $(cd "$WORK" && ls range*.h5 | tr '\n' ' ')"
[ "$(grep -c "skipped (-skip_realizations)" "$WORK/range.log")" = 2 ] || fail "the skipped realisations are not named in the log"
"$RUN" $SMALL -output "$WORK/range.h5" -seed 5 -realizations 3 -skip_realizations 0 -print_options >"$WORK/options.txt" || fail "-print_options failed"
[ "$(cd "$WORK" && ls range*.h5)" = range-r0001.h5 ] || fail "-print_options wrote a run file"
"$RUN" $SMALL -output "$WORK/one.h5" -seed 5 -first_realization 1 >/dev/null 2>&1 || fail "realisation 1 alone failed"
$COMPARE "$WORK/one-r0001.h5" "$WORK/range-r0001.h5" || fail "realisation 1 of a skipping run differs from realisation 1 alone"
PYTHONPATH="$(dirname "$0")/../../analysis" /usr/bin/python3 -c "
import h5py, sys
from realisation_summary import options_hash, options_of, run_options
printed = open(sys.argv[1]).read()
assert '-print_options' not in printed, printed
assert options_hash(run_options(printed)) == options_hash(options_of(h5py.File(sys.argv[2]))), printed" "$WORK/options.txt" "$WORK/range-r0001.h5" \
  || fail "-print_options does not give the run file's options hash"

"$RUN" $SMALL -output "$WORK/other.h5" -seed 6 || fail "run with another seed failed"
$COMPARE "$WORK/full.h5" "$WORK/other.h5" >/dev/null 2>&1 && fail "another seed gave identical numbers"
# The toy control: a run killed after the contraction step resumes with the contracted
# linker rest lengths and ends exactly as an uninterrupted run.
TOY="-box_side 20 -cavity_count 1 -cavity_radius 4.5 -inclusion_type floppy -linker_count 12 -linker_active 1
     -relax_criterion force -relax_force_sq_atol 1e-6 -shear_gamma_max 0.01 -progress 0"
"$RUN" $TOY -output "$WORK/toy-full.h5" || fail "uninterrupted toy run failed"
"$RUN" $TOY -output "$WORK/toy-killed.h5" -abort_after_step 0
[ $? -ne 0 ] || fail "the simulated kill of the toy run did not end the process with an error status"
"$RUN" $TOY -output "$WORK/toy-killed.h5" >"$WORK/toy-resume.log" 2>&1 || fail "resumed toy run failed"
$COMPARE "$WORK/toy-full.h5" "$WORK/toy-killed.h5" || fail "resumed toy run differs from the uninterrupted one"
finish
