#!/usr/bin/env bash
# spherofiber-spheroid: a short periodic bulk-tissue run writes its time series; bad input stops
# with a message naming the problem and no output file.
. "$(dirname "$0")/common.sh"
SPHEROID=${SPHEROFIBER_SPHEROID:?set SPHEROFIBER_SPHEROID to the spherofiber-spheroid executable}

"$SPHEROID" -bulk_side 5 -spheroid_s0 5.6 -spheroid_time 0.5 -spheroid_record_interval 0.25 -seed 3 -progress 0 \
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
  local name=$1 expected=$2; shift 2
  "$SPHEROID" -spheroid_time 0.5 -output "$WORK/$name.h5" "$@" >"$WORK/$name.log" 2>&1 && fail "$name: exit status 0"
  grep -qF -- "$expected" "$WORK/$name.log" || { fail "$name: message lacks '$expected'"; cat "$WORK/$name.log"; }
  ls "$WORK/$name".h5* >/dev/null 2>&1 && fail "$name: an output file was written"
  echo "ok: $name -> $(grep -m1 -F -- "$expected" "$WORK/$name.log")"
}
expect_rejected small_box "-bulk_side = 3" -bulk_side 3
expect_rejected radius_in_bulk "has no meaning for a bulk tissue" -bulk_side 6 -spheroid_radius 3
expect_rejected misspelled "-spheroid_sO" -spheroid_sO 5.4
expect_rejected new_length "new-length factor" -reconnect_new_length_factor 0.5
finish
