#!/usr/bin/env bash
# Composite set-ups that once failed: each must build its spheroid and finish a short run.
# - 1 x R3, seed 1, realisation 13: a boundary cell joined to the spheroid by a single face,
#   whose exterior patch, merged into one polygon, would have lain on that face
#   (merge_exterior_patches refused the flattened cell; the patch is now kept as it is).
. "$(dirname "$0")/common.sh"
top=$(cd "$(dirname "$0")/../.." && pwd)
"$RUN" -options_file "$top/options/composite.opts" -options_file "$top/options/cavities-1xR3.opts" \
  -options_file "$top/options/spheroid-solid.opts" -options_file "$top/options/linkers-passive.opts" \
  -pretreat_time 0.01 -shear_gamma_max 0.005 -first_realization 13 -realizations 1 -progress 0 \
  -output "$WORK/r3.h5" >"$WORK/r3.log" 2>&1 || { fail "1 x R3 realisation 13 did not run"; tail -3 "$WORK/r3.log"; }
/usr/bin/python3 -c "import h5py, sys; assert h5py.File(sys.argv[1]).attrs['complete'] == 1" "$WORK/r3-r0013.h5" \
  || fail "1 x R3 realisation 13 left no finished file"
finish
