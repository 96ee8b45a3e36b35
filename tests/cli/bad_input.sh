#!/usr/bin/env bash
# Invalid input stops with a message naming the problem, a non-zero exit status and no
# output file (nor a temporary one).
. "$(dirname "$0")/common.sh"

expect_rejected() { # name, expected message fragment, options...
  local name=$1 expected=$2; shift 2
  local out="$WORK/$name.h5"
  "$RUN" $SMALL -output "$out" "$@" >"$WORK/$name.log" 2>&1
  local status=$?
  local before=$failures
  [ "$status" -ne 0 ] || fail "$name: exit status 0"
  grep -qF -- "$expected" "$WORK/$name.log" || { fail "$name: message lacks '$expected'"; cat "$WORK/$name.log"; }
  ls "$WORK/$name".h5* >/dev/null 2>&1 && fail "$name: an output file was written"
  [ "$failures" -eq "$before" ] && echo "ok: $name -> $(grep -m1 -F -- "$expected" "$WORK/$name.log")"
}

printf -- '-network_p 0.8\n-netwrok_ks 5\n' >"$WORK/misspelled.opts"
printf -- '-network_p 1.5\n' >"$WORK/p.opts"
printf -- '-network_ks -1\n' >"$WORK/ks.opts"
printf -- '-box_side 32\n-cavity_count 1\n-cavity_radius 20\n' >"$WORK/radius.opts"

expect_rejected misspelled "-netwrok_ks" -options_file "$WORK/misspelled.opts"
expect_rejected p_outside "-network_p = 1.5" -options_file "$WORK/p.opts"
expect_rejected negative_ks "-network_ks = -1" -options_file "$WORK/ks.opts"
expect_rejected radius "-cavity_radius = 20" -options_file "$WORK/radius.opts"
expect_rejected dgamma "-shear_dgamma = 0" -shear_dgamma 0
expect_rejected negative_kb "-network_kb = -0.5" -network_kb -0.5
expect_rejected box "-box_side" -box_side 10
expect_rejected criterion "-relax_criterion" -relax_criterion energetic
expect_rejected fire_dt "-tao_fire_dt_max" -tao_fire_dt_max -1
expect_rejected options_file "$WORK/missing.opts" -options_file "$WORK/missing.opts"
expect_rejected lammps "$WORK/missing.data" -network_read_lammps "$WORK/missing.data"
expect_rejected cavities "could not place" -box_side 32 -cavity_count 60 -cavity_radius 4
expect_rejected inclusion_type "unknown inclusion type 'stiff'" -cavity_count 1 -cavity_radius 2.5 -inclusion_type stiff
expect_rejected inclusion_alone "-inclusion_type = rigid" -inclusion_type rigid
expect_rejected linker_q "-linker_q = 1.5" -cavity_count 1 -cavity_radius 2.5 -inclusion_type rigid -linker_q 1.5
expect_rejected linker_count "exceeds the" -cavity_count 1 -cavity_radius 2.5 -inclusion_type rigid -linker_count 5000
expect_rejected active_newton "cannot follow" -cavity_count 1 -cavity_radius 2.5 -inclusion_type rigid -linker_count 4 -linker_active 1 -tao_type nls
expect_rejected spheroids_alone "-spheroids = true" -spheroids
expect_rejected spheroids_and_inclusion "choose one" -cavity_count 1 -cavity_radius 2.5 -spheroids -inclusion_type rigid
expect_rejected pretreat_time "-pretreat_time = 0.0123" -cavity_count 1 -cavity_radius 2.5 -spheroids -pretreat_time 0.0123
expect_rejected spheroid_s0 "-spheroid_s0 = -5" -cavity_count 1 -cavity_radius 2.5 -spheroids -spheroid_s0 -5
expect_rejected spheroid_source "Unknown option crystal for -spheroid_source" -cavity_count 1 -cavity_radius 2.5 -spheroids -spheroid_source crystal
expect_rejected bulk_relax_time "-spheroid_bulk_relax_time = -1" -cavity_count 1 -cavity_radius 2.5 -spheroids -spheroid_source bulk -spheroid_bulk_relax_time -1
expect_rejected pretreated_from "cannot open" -cavity_count 1 -cavity_radius 2.5 -spheroids -pretreat_time 0 -pretreated_from "$WORK/missing.h5"
expect_rejected snapshot_strain "-snapshot_strains = 0.0123" -snapshot_strains 0,0.0123
expect_rejected skip_outside "-skip_realizations = 3: must lie in the range" -realizations 3 -skip_realizations 0,3
expect_rejected skip_too_many "-skip_realizations = 3: lists more indices than -realizations runs" -realizations 2 -skip_realizations 0,1,1
expect_rejected force_tolerance "-relax_force_sq_atol = -1" -relax_force_sq_atol -1
# The kernel choice, read before anything starts.
SPHEROFIBER_KERNELS=avx9 expect_rejected kernels "SPHEROFIBER_KERNELS = 'avx9'"
# Seeds take the full 64-bit range, or are refused with it; the step count is bounded.
expect_rejected seed_too_large "-seed = 18446744073709551616: must be an integer in [0, 18446744073709551615]" -seed 18446744073709551616
expect_rejected seed_negative "-seed = -1: must be an integer" -seed -1
expect_rejected steps "gives more than 10^6 strain steps" -shear_dgamma 1e-9
expect_rejected steps_huge "gives more than 10^6 strain steps" -shear_gamma_max 1e300
# The output path: not a folder, in a folder that exists.
mkdir -p "$WORK/folder.h5"
"$RUN" $SMALL -output "$WORK/folder.h5" >"$WORK/folder.log" 2>&1 && fail "a folder as -output was accepted"
grep -qF "is a folder: name a file" "$WORK/folder.log" || fail "a folder as -output: no message"
expect_rejected missing_folder "the folder $WORK/nowhere does not exist" -output "$WORK/nowhere/run.h5"
# A YAML options file with a syntax error: its file, line and column.
printf 'box_side: 12\nnetwork_p: [0.8\nshear_gamma_max: 0.01\n' >"$WORK/bad.yaml"
expect_rejected yaml "$WORK/bad.yaml:3:" -options_file_yaml "$WORK/bad.yaml"
# Seeds 1 and 2^32 + 1 are different realisations.
"$RUN" $SMALL -shear_gamma_max 0 -seed 1 -output "$WORK/s1.h5" >/dev/null 2>&1 || fail "seed 1 run failed"
"$RUN" $SMALL -shear_gamma_max 0 -seed 4294967297 -output "$WORK/s2.h5" >/dev/null 2>&1 || fail "seed 2^32 + 1 run failed"
/usr/bin/python3 -c "
import h5py, numpy as np, sys
a, b = (h5py.File(p)['network/bonds'][()] for p in sys.argv[1:])
assert a.shape != b.shape or not np.array_equal(a, b)" "$WORK/s1.h5" "$WORK/s2.h5" || fail "seed 2^32 + 1 gave the network of seed 1"
# LAMMPS data files broken in structure or geometry, each named with its line.
"$RUN" $SMALL -box_side 8 -shear_gamma_max 0 -network_write_lammps "$WORK/good.data" -output "$WORK/good.h5" >/dev/null 2>&1 \
  || fail "writing a LAMMPS file failed"
break_data() { # name, python statement on `sections` (dict of name -> list of token lists)
  /usr/bin/python3 - "$WORK/good.data" "$WORK/$1.data" "$2" <<'PY'
import sys
lines = open(sys.argv[1]).read().split("\n")
sections, current = {}, None
for i, line in enumerate(lines):
    words = line.split("#")[0].split()
    if words and not words[0].lstrip("-").replace(".", "").isdigit():
        current = words[0]
    elif words and current:
        sections.setdefault(current, []).append((i, words))
exec(sys.argv[3])
for rows in sections.values():
    for i, words in rows:
        lines[i] = " ".join(words)
open(sys.argv[2], "w").write("\n".join(lines))
PY
}
break_data self_bond 'b = sections["Bonds"][0][1]; b[3] = b[2]'
break_data duplicate_atom 'sections["Atoms"][1][1][0] = sections["Atoms"][0][1][0]'
break_data outside 'sections["Atoms"][0][1][3] = "100"'
break_data long_bond 'atoms = {w[0]: float(w[5]) for _, w in sections["Atoms"]}; low = [a for a, z in atoms.items() if z < -2]; high = [a for a, z in atoms.items() if z > 2]; b = sections["Bonds"][0][1]; b[2], b[3] = low[0], high[0]'
break_data bad_angle 'a = sections["Angles"][0][1]; a[3] = a[2]'
expect_rejected lammps_self_bond "to itself" -network_read_lammps "$WORK/self_bond.data"
expect_rejected lammps_duplicate_atom "duplicate atom ID" -network_read_lammps "$WORK/duplicate_atom.data"
expect_rejected lammps_outside "lies outside the box in x" -network_read_lammps "$WORK/outside.data"
expect_rejected lammps_long_bond "outside (0, L/2)" -network_read_lammps "$WORK/long_bond.data"
expect_rejected lammps_bad_angle "is not two distinct bonds" -network_read_lammps "$WORK/bad_angle.data"
finish
