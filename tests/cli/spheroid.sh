#!/usr/bin/env bash
# spherofiber-spheroid: a short periodic bulk-tissue run writes its time series; bad input (an
# invalid value, an unknown option, an option under the name it had before it took
# spherofiber-run's) stops with a message naming the problem, a non-zero exit and no output file.
. "$(dirname "$0")/common.sh"
SPHEROID=${SPHEROFIBER_SPHEROID:?set SPHEROFIBER_SPHEROID to the spherofiber-spheroid executable}

"$SPHEROID" -bulk_side 5 -spheroid_s0 5.6 -pretreat_time 0.5 -pretreat_record_interval 0.25 -seed 3 -progress 0 \
  -output "$WORK/bulk.h5" >"$WORK/bulk.log" 2>&1 || { fail "bulk run: exit status $?"; cat "$WORK/bulk.log"; }
/usr/bin/python3 - "$WORK/bulk.h5" <<'PY' || fail "bulk run output"
import sys, h5py
f = h5py.File(sys.argv[1], "r")
assert f.attrs["bulk_side"] == 5 and f.attrs["cells"] == 125, dict(f.attrs)
e = f["series/energy"][()]
assert len(e) == 3 and e[-1] < e[0], e
assert (f["series/tension_energy"][()] == 0).all()  # no exterior polygon in a bulk tissue
print("ok: bulk tissue, 125 cells, E_VM", e[0], "->", e[-1])
PY

expect_rejected() { # name, expected message fragment, options...
  local name=$1 expected=$2 before=$failures; shift 2
  "$SPHEROID" -pretreat_time 0.5 -output "$WORK/$name.h5" "$@" >"$WORK/$name.log" 2>&1 && fail "$name: exit status 0"
  grep -qF -- "$expected" "$WORK/$name.log" || { fail "$name: message lacks '$expected'"; cat "$WORK/$name.log"; }
  ls "$WORK/$name".h5* >/dev/null 2>&1 && fail "$name: an output file was written"
  grep -q " cells, " "$WORK/$name.log" && fail "$name: the tissue was built before the refusal"
  [ "$failures" = "$before" ] && echo "ok: $name -> $(grep -m1 -F -- "$expected" "$WORK/$name.log")"
}
expect_rejected small_box "-bulk_side = 3" -bulk_side 3
expect_rejected radius_in_bulk "has no meaning for a bulk tissue" -bulk_side 6 -spheroid_radius 3
expect_rejected misspelled "unknown or unused option(s): -spheroid_sO" -spheroid_sO 5.4
expect_rejected unknown "unknown or unused option(s): -spheroid_prerelax_time" -spheroid_prerelax_time 1
expect_rejected new_length "-reconnect_new_length_factor = 0.5: must exceed 1" -reconnect_new_length_factor 0.5
expect_rejected not_a_step_multiple "-pretreat_record_interval = 0.0013" -pretreat_record_interval 0.0013
expect_rejected no_folder "the folder $WORK/missing does not exist" -output "$WORK/missing/out.h5"
# The options renamed to spherofiber-run's names: on the command line and in an options file
# (classic and YAML), the old name is refused before any work, naming the new one.
expect_rejected old_time "-spheroid_time was renamed -pretreat_time" -spheroid_time 0.5
expect_rejected old_dt "-spheroid_dt was renamed -pretreat_dt" -spheroid_dt 0.01
expect_rejected old_record "-spheroid_record_interval was renamed -pretreat_record_interval" -spheroid_record_interval 0.25
expect_rejected old_interval "-reconnect_interval was renamed -pretreat_reconnect_interval" -reconnect_interval 10
printf -- '-spheroid_radius 3\n-spheroid_dt 0.01   # the old name\n' >"$WORK/old.opts"
expect_rejected old_in_file "-spheroid_dt was renamed -pretreat_dt" -options_file "$WORK/old.opts"
printf 'spheroid_radius: 3\nreconnect_interval: 10\n' >"$WORK/old.yaml"
expect_rejected old_in_yaml "-reconnect_interval was renamed -pretreat_reconnect_interval" -options_file_yaml "$WORK/old.yaml"
finish
