#!/usr/bin/env bash
# The composite protocol (spheroid, network, dynamic linkers) is reproducible, and a run killed
# during the shear stage resumes from its own output (tissue topology, linkers, counters) and
# ends exactly as an uninterrupted run. A run started from another run's pretreated state
# (-pretreated_from) continues exactly as that run did.
. "$(dirname "$0")/common.sh"
COMPARE="/usr/bin/python3 $(dirname "$0")/compare_runs.py"
COMPOSITE="-box_side 20 -cavity_count 1 -cavity_radius 3 -spheroids -linker_active -spheroid_prerelax_time 0.5 -pretreat_time 1
           -pretreat_record_interval 0.5 -shear_gamma_max 0.015 -snapshot_strains 0,0.01 -progress 0"

"$RUN" $COMPOSITE -output "$WORK/full.h5" || fail "uninterrupted composite run failed"
"$RUN" $COMPOSITE -output "$WORK/again.h5" || fail "repeated composite run failed"
$COMPARE "$WORK/full.h5" "$WORK/again.h5" || fail "same seed, different numbers"
/usr/bin/python3 -c "
import h5py, sys
import numpy as np
f = h5py.File(sys.argv[1])
assert f['steps/restarts'][()].sum() > 0, 'no reconnection during the FIRE stages: the test would not exercise them'
assert f['tissue/polygon_ids'].shape[0] == f['tissue/polygon_offsets'].shape[0] - 1
# The turnover columns recomputed from their definitions (paper, Eqs. linker_update_activity,
# normalized_linker_turnover): M_k = ceil(its / 1000), A_L = new / M_k, N_new sums the shear
# stages (gamma > 0), chi_L = N_new / N_LS(0).
s = f['steps']
new, its = s['new_assignments'][()], s['iterations'][()]
m = np.maximum(1, -(-its // 1000))
assert (s['logged_intervals'][()] == m).all() and np.allclose(s['A_L'][()], new / m, rtol=0, atol=1e-15)
n_new = np.concatenate([[0], np.cumsum(new[1:])])
assert (s['N_new'][()] == n_new).all() and np.allclose(s['chi_L'][()], n_new / s['N_LS'][0], rtol=0, atol=1e-15)
# Linker bookkeeping: each stage's count is the last one plus new minus removed.
n = s['N_LS'][()]
assert (n[1:] == n[:-1] + new[1:] - s['removed_vanished'][1:] - s['removed_invalid'][1:]).all()
# The gamma = 0 cell table: one row per cell of the tissue then, layers from 1 (exterior cells),
# volumes near V0 = 1, tau_max >= 0 and 0 <= Delta <= 1.
c = f['cells_at_zero']
cells = f['snapshots/step_0000/tissue/cell_offsets'].shape[0] - 1
assert all(c[k].shape == (cells,) for k in c), 'one row per cell'
layer = c['layer'][()]
assert layer.min() == 1 and set(range(1, layer.max() + 1)) == set(layer), 'layers 1, 2, ... without gaps'
assert abs(c['volume'][()].mean() - 1) < 0.2 and (c['tau_max'][()] >= 0).all()
assert ((c['anisotropy'][()] >= 0) & (c['anisotropy'][()] <= 1)).all()
" "$WORK/full.h5" || fail "the composite run did not record reconnections, its tissue or consistent turnover columns"

"$RUN" $COMPOSITE -output "$WORK/killed.h5" -abort_after_step 1
[ $? -ne 0 ] || fail "the simulated kill did not end the process with an error status"
/usr/bin/python3 -c "import h5py,sys; f=h5py.File(sys.argv[1]); assert f.attrs['complete']==0 and len(f['steps/gamma'])==2" "$WORK/killed.h5" \
  || fail "killed run did not leave 2 finished steps in an unfinished file"
"$RUN" $COMPOSITE -output "$WORK/killed.h5" >"$WORK/resume.log" 2>&1 || fail "resumed composite run failed"
$COMPARE "$WORK/full.h5" "$WORK/killed.h5" || fail "resumed composite run differs from the uninterrupted one"
# A real SIGKILL, as soon as the first shear step is reported: it lands at an arbitrary point of
# the later relaxations or file writes, and the resumed run must still end bit-identically.
"$RUN" $COMPOSITE -progress 1 -output "$WORK/sigkilled.h5" >"$WORK/sigkilled.log" 2>&1 &
victim=$!
for _ in $(seq 6000); do grep -q "step   1/3" "$WORK/sigkilled.log" && break; kill -0 $victim 2>/dev/null || break; sleep 0.05; done
kill -KILL $victim 2>/dev/null
wait $victim 2>/dev/null
[ $? -eq 137 ] || fail "the composite run was not killed by SIGKILL during the shear stage (it ended first)"
/usr/bin/python3 -c "import h5py,sys; f=h5py.File(sys.argv[1]); assert f.attrs['complete']==0 and len(f['steps/gamma'])>=2" "$WORK/sigkilled.h5" \
  || fail "the SIGKILLed run did not leave an unfinished file with its first shear step"
"$RUN" $COMPOSITE -output "$WORK/sigkilled.h5" >"$WORK/sigkilled-resume.log" 2>&1 || fail "resumed SIGKILLed composite run failed"
$COMPARE "$WORK/full.h5" "$WORK/sigkilled.h5" || fail "resumed SIGKILLed composite run differs from the uninterrupted one"
"$RUN" $COMPOSITE -output "$WORK/full.h5" >"$WORK/skip.log" 2>&1 || fail "rerun of a finished composite file failed"
grep -q "already complete" "$WORK/skip.log" || fail "a finished composite file was not skipped"

# The pretreatment's build stays on record in the runs started from it.
/usr/bin/python3 -c "import h5py,sys; h5py.File(sys.argv[1], 'r+').attrs['builds'] = 'the-pretreatment-build'" "$WORK/full.h5"
"$RUN" $COMPOSITE -output "$WORK/branch.h5" -pretreated_from "$WORK/full.h5" >"$WORK/branch.log" 2>&1 || fail "run from a pretreated state failed"
$COMPARE "$WORK/full.h5" "$WORK/branch.h5" || fail "the run from the pretreated state differs from the run that made it"
BUILD=$("$RUN" -help 2>/dev/null | sed -n 's/^spherofiber-run built from //p')
/usr/bin/python3 -c "import h5py,sys; b = h5py.File(sys.argv[1]).attrs['builds'].decode(); assert b == 'the-pretreatment-build,' + sys.argv[2], b" \
  "$WORK/branch.h5" "$BUILD" || fail "the run from a pretreated state does not record the pretreatment's build before its own"
/usr/bin/python3 -c "import h5py,math,sys; c = h5py.File(sys.argv[1]).attrs['cpu_seconds']; assert c > 0 and math.isfinite(c), c" "$WORK/branch.h5" \
  || fail "the run from a pretreated state records no CPU time of its own"
# Where the pretreated state came from is not part of the model: a run that pretreated itself
# resumes with -pretreated_from, and a run from a pretreated state resumes without it.
"$RUN" $COMPOSITE -output "$WORK/sigkilled.h5" -pretreated_from "$WORK/branch.h5" >"$WORK/from-added.log" 2>&1 \
  || fail "a finished run was refused when -pretreated_from was added"
grep -q "already complete" "$WORK/from-added.log" || fail "a finished run with -pretreated_from added was not skipped"
"$RUN" $COMPOSITE -output "$WORK/branch.h5" >"$WORK/from-dropped.log" 2>&1 || fail "a finished run was refused when -pretreated_from was dropped"
# Spheroids cut from a relaxed bulk tissue: a resumed run and a run from the pretreated state
# build their spheroids without the bulk relaxation (the saved tissue replaces them), and still
# continue exactly.
BULK="$COMPOSITE -spheroid_source bulk -spheroid_bulk_relax_time 0.5 -spheroid_prerelax_time 0"
"$RUN" $BULK -output "$WORK/bulk.h5" || fail "composite run with the bulk source failed"
$COMPARE "$WORK/full.h5" "$WORK/bulk.h5" >/dev/null 2>&1 && fail "-spheroid_source bulk changed nothing"
"$RUN" $BULK -output "$WORK/bulk-killed.h5" -abort_after_step 1
"$RUN" $BULK -output "$WORK/bulk-killed.h5" >"$WORK/bulk-resume.log" 2>&1 || fail "resumed bulk-source run failed"
$COMPARE "$WORK/bulk.h5" "$WORK/bulk-killed.h5" || fail "resumed bulk-source run differs from the uninterrupted one"
"$RUN" $BULK -output "$WORK/bulk-branch.h5" -pretreated_from "$WORK/bulk.h5" >"$WORK/bulk-branch.log" 2>&1 || fail "bulk-source run from a pretreated state failed"
$COMPARE "$WORK/bulk.h5" "$WORK/bulk-branch.h5" || fail "the bulk-source run from the pretreated state differs from the run that made it"
"$RUN" $COMPOSITE -linker_active 0 -output "$WORK/passive.h5" -pretreated_from "$WORK/full.h5" >"$WORK/passive.log" 2>&1 \
  || fail "passive run from a pretreated state failed"
# The fixed objective of the solver study: no contraction, renewal or reconnection in any stage.
"$RUN" $COMPOSITE -linker_active 0 -linker_renewal 0 -output "$WORK/frozen.h5" -pretreated_from "$WORK/full.h5" >"$WORK/frozen.log" 2>&1 \
  || fail "run with a frozen linker set failed"
/usr/bin/python3 -c "
import h5py, sys
s = h5py.File(sys.argv[1])['steps']
for column in ('new_assignments', 'removed_vanished', 'removed_invalid', 'restarts', 'contraction_updates'):
    assert (s[column][()] == 0).all(), column + ' is not zero with -linker_active 0 -linker_renewal 0'
assert len(set(s['N_LS'][()])) == 1, 'the linker number changed'
" "$WORK/frozen.h5" || fail "-linker_renewal 0 did not freeze the linker set"
"$RUN" $COMPOSITE -seed 9 -output "$WORK/other-seed.h5" -pretreated_from "$WORK/full.h5" >"$WORK/other-seed.log" 2>&1
[ $? -ne 0 ] && grep -q "not the finished pretreatment of this realisation" "$WORK/other-seed.log" && [ ! -e "$WORK/other-seed.h5" ] \
  || fail "a pretreated state of another seed was accepted"
finish
