#!/usr/bin/env bash
# Every scene options file, alone and combined with every solver preset, is accepted: no
# unknown or unused option, a completed gamma = 0 step and a readable output file.
. "$(dirname "$0")/common.sh"
top=$(cd "$(dirname "$0")/../.." && pwd)
cd "$top"
for scene in options/intact.opts options/voided-1xR4.77.opts options/voided-8xR3.opts options/default.opts; do
  for preset in "" options/solver-*.opts; do
    name=$(basename "$scene" .opts)${preset:+-$(basename "$preset" .opts)}
    "$RUN" -options_file "$scene" ${preset:+-options_file "$preset"} -shear_gamma_max 0 -progress 0 \
      -output "$WORK/$name.h5" >"$WORK/$name.log" 2>&1 || { fail "$name rejected:"; tail -3 "$WORK/$name.log"; continue; }
    /usr/bin/python3 -c "import h5py,sys; assert h5py.File(sys.argv[1]).attrs['complete'] == 1" "$WORK/$name.h5" \
      || fail "$name: no complete output"
  done
done
# The toy-control conditions with their FIRE preset, on a 20^3 box (cavity R = 4.5, 12
# linkers) so that the gamma = 0 relaxation stays short.
for scene in options/toy-*-*.opts; do
  name=$(basename "$scene" .opts)
  "$RUN" -options_file "$scene" -options_file options/solver-fire-toy.opts -box_side 20 -cavity_radius 4.5 -linker_count 12 \
    -shear_gamma_max 0 -progress 0 -output "$WORK/$name.h5" >"$WORK/$name.log" 2>&1 || { fail "$name rejected:"; tail -3 "$WORK/$name.log"; continue; }
  /usr/bin/python3 -c "import h5py,sys; f=h5py.File(sys.argv[1]); assert f.attrs['complete'] == 1 and len(f['linkers/pairs']) == 12" \
    "$WORK/$name.h5" || fail "$name: no complete output with 12 linkers"
done
# The composite files: every geometry as a composite (solid, passive) and as its matched
# voided control (intact.opts + the geometry); the fluid state and the active and slow
# contraction files once (no pretreatment, gamma = 0 only, the stage capped at 4000 FIRE
# iterations: to stay short; a fluid-like stage from the unrelaxed cut takes ~30 000).
check_complete() { /usr/bin/python3 -c "import h5py,sys; assert h5py.File(sys.argv[1]).attrs['complete'] == 1" "$1" || fail "$1: no complete output"; }
for geometry in options/cavities-*.opts; do
  name=$(basename "$geometry" .opts)
  "$RUN" -options_file options/composite.opts -options_file "$geometry" -options_file options/spheroid-solid.opts \
    -options_file options/linkers-passive.opts -spheroid_prerelax_time 0 -pretreat_time 0 -shear_gamma_max 0 -progress 0 -output "$WORK/c-$name.h5" \
    >"$WORK/c-$name.log" 2>&1 || { fail "composite $name rejected:"; tail -3 "$WORK/c-$name.log"; continue; }
  check_complete "$WORK/c-$name.h5"
  "$RUN" -options_file options/intact.opts -options_file "$geometry" -shear_gamma_max 0 -progress 0 -output "$WORK/v-$name.h5" \
    >"$WORK/v-$name.log" 2>&1 || { fail "voided $name rejected:"; tail -3 "$WORK/v-$name.log"; continue; }
  check_complete "$WORK/v-$name.h5"
done
for slow in "" options/linkers-slow2x.opts options/linkers-slow4x.opts; do
  "$RUN" -options_file options/composite.opts -options_file options/cavities-1xR3.opts -options_file options/spheroid-fluid.opts \
    -options_file options/linkers-active.opts ${slow:+-options_file "$slow"} -spheroid_prerelax_time 0 -pretreat_time 0 -shear_gamma_max 0 -stage_max_iterations 4000 \
    -progress 0 -output "$WORK/active.h5" -resume 0 >"$WORK/active.log" 2>&1 || { fail "active composite ${slow} rejected:"; tail -3 "$WORK/active.log"; }
done
for wrapper in options/*-newton.opts; do
  "$RUN" -options_file "$wrapper" -shear_gamma_max 0 -progress 0 -output "$WORK/w.h5" -resume 0 >"$WORK/w.log" 2>&1 \
    || { fail "$wrapper rejected:"; tail -3 "$WORK/w.log"; }
done
# Spheroids cut from a relaxed bulk tissue (1 t0 of bulk relaxation here, to stay short).
"$RUN" -options_file options/composite.opts -options_file options/cavities-1xR3.opts -options_file options/spheroid-solid.opts \
  -options_file options/linkers-passive.opts -options_file options/spheroid-from-bulk.opts -spheroid_bulk_relax_time 1 -pretreat_time 0 \
  -shear_gamma_max 0 -progress 0 -output "$WORK/bulk.h5" >"$WORK/bulk.log" 2>&1 || { fail "spheroid-from-bulk rejected:"; tail -3 "$WORK/bulk.log"; }
check_complete "$WORK/bulk.h5"
# The box files of the finite-size study with its R = 6 voided control (gamma = 0): the box has
# the file's side, H = L - 2 and V_norm = H^3, and the cavity sits at the centre.
for box in options/box-L*.opts; do
  name=$(basename "$box" .opts)
  "$RUN" -options_file options/intact.opts -options_file options/cavities-1xR6.opts -options_file "$box" -shear_gamma_max 0 -progress 0 \
    -output "$WORK/$name.h5" >"$WORK/$name.log" 2>&1 || { fail "$name rejected:"; tail -3 "$WORK/$name.log"; continue; }
  /usr/bin/python3 - "$WORK/$name.h5" "${name#box-L}" <<'PY' || fail "$name: not a complete L = ${name#box-L} scene with H = L - 2, V_norm = H^3"
import sys, h5py, numpy as np
f = h5py.File(sys.argv[1]); a = f["network"].attrs; side = float(sys.argv[2])
assert f.attrs["complete"] == 1 and a["L"] == side and a["H"] == side - 2 and a["V_norm"] == (side - 2) ** 3, (a["L"], a["H"], a["V_norm"])
assert np.array_equal(f["network/cavities"][()].ravel(), [0, 0, 0, 6])
PY
done
for reading in options/network-*.opts; do
  name=$(basename "$reading" .opts)
  "$RUN" -options_file options/intact.opts -options_file "$reading" -shear_gamma_max 0 -progress 0 -output "$WORK/$name.h5" \
    >"$WORK/$name.log" 2>&1 || { fail "$name rejected:"; tail -3 "$WORK/$name.log"; }
  # /network reports the construction, the retained fraction, z and the plate-to-plate ropes,
  # the latter as analysis/spanning_fibers.py counts them from the stored bonds.
  /usr/bin/python3 - "$WORK/$name.h5" "$top/analysis" <<'PY' || fail "$name: /network does not report its construction"
import sys; sys.path.insert(0, sys.argv[2])
import h5py, numpy as np
from spanning_fibers import plate_to_plate_lines
f = h5py.File(sys.argv[1]); net = f["network"]; a = net.attrs
x0 = net["positions"][()]; bonds = net["bonds"][()]; fixed = net["fixed"][()].astype(bool)
lines = plate_to_plate_lines(bonds, x0, fixed, a["L"], a["H"])
assert (a["N_plus"], a["N_minus"]) == (lines[1], lines[-1]), (a["N_plus"], a["N_minus"], lines)
assert a["lattice_bonds"] == 11776 and a["built_bonds"] == a["N_b"] and np.isclose(a["retained_fraction"], a["N_b"] / 11776)
assert np.isclose(a["z"], 2 * a["N_b"] / a["N_n"])
import re
chosen = re.findall(r"-network_construction (\S+)", f.attrs["options"].decode())  # the last one wins
name = (chosen[-1] if chosen else "loop_cut").encode()
assert a["construction"] == name and (a["loops_cut"] > 0) == (name == b"loop_cut"), (a["construction"], a["loops_cut"])
PY
done
SMALL_SCENE="-options_file options/intact.opts -box_side 12 -shear_gamma_max 0.01 -progress 0"
# The same options as YAML (PETSc's -options_file_yaml).
printf 'box_side: 12\nnetwork_p: 0.8\nshear_gamma_max: 0.01\nprogress: false\n' >"$WORK/scene.yaml"
"$RUN" -options_file_yaml "$WORK/scene.yaml" -output "$WORK/yaml.h5" >"$WORK/yaml.log" 2>&1 || fail "YAML options rejected"
/usr/bin/python3 -c "import h5py,sys; f=h5py.File(sys.argv[1]); assert f['network'].attrs['N_n'] == 324 and len(f['steps/gamma']) == 3" \
  "$WORK/yaml.h5" || fail "YAML options not applied (12^3 box: 324 nodes, 3 steps)"
# The analysis scripts the docs point users at run from the command line on a run file.
"$RUN" $SMALL_SCENE -snapshot_strains 0,0.01 -output "$WORK/snap.h5" >"$WORK/snap.log" 2>&1 || fail "snapshot run failed"
for script in snapshot_xdmf spanning_fibers prestress_budget; do
  /usr/bin/python3 "$top/analysis/$script.py" "$WORK/snap.h5" >"$WORK/$script.out" 2>&1 || { fail "analysis/$script.py RUN.h5 failed"; tail -3 "$WORK/$script.out"; }
done
[ -s "$WORK/snap-step_0002.xdmf" ] && [ -s "$WORK/snap-step_0002.h5" ] || fail "snapshot_xdmf.py wrote no ParaView files"
finish
