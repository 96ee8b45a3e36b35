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
expect_rejected force_tolerance "-relax_force_sq_atol = -1" -relax_force_sq_atol -1
finish
