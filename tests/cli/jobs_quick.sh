#!/usr/bin/env bash
# Quick mode of the vertex-model jobs: each runs end to end (runs, table, figure) on a tiny case,
# and a second call of the resumable crossover job redoes no finished run.
. "$(dirname "$0")/common.sh"
export SPHEROFIBER_SPHEROID=${SPHEROFIBER_SPHEROID:?set SPHEROFIBER_SPHEROID to the spherofiber-spheroid executable}
top=$(cd "$(dirname "$0")/../.." && pwd)

S0_VALUES="5.2 5.6" bash "$top/jobs/tissue-crossover.sh" "$WORK/tc" 2 1 5 2 >"$WORK/tc.log" 2>&1 || { fail "tissue-crossover job"; tail -5 "$WORK/tc.log"; }
[ "$(grep -c '^| 5\.[26] | 1 |' "$WORK/tc/table.md")" = 2 ] || { fail "tissue-crossover table lacks its two rows"; cat "$WORK/tc/table.md"; }
[ -s "$WORK/tc/tissue-crossover.png" ] || fail "tissue-crossover figure missing"
before=$(stat -c %Y "$WORK"/tc/*.h5 | sort | tr '\n' ' ')
sleep 1
S0_VALUES="5.2 5.6" bash "$top/jobs/tissue-crossover.sh" "$WORK/tc" 2 1 5 2 >"$WORK/tc2.log" 2>&1 || fail "tissue-crossover job, second call"
[ "$(stat -c %Y "$WORK"/tc/*.h5 | sort | tr '\n' ' ')" = "$before" ] || fail "tissue-crossover redid a finished run"
echo "ok: tissue-crossover quick mode, resumed without redoing runs"

SPHEROID_OUT="$WORK/ss" bash "$top/jobs/spheroid-standalone.sh" 1 1 2 >"$WORK/ss.log" 2>&1 || { fail "spheroid-standalone job"; tail -5 "$WORK/ss.log"; }
[ "$(grep -c '^| 5\(\.8\)\? | 1 |' "$WORK/ss/table.md")" = 2 ] || { fail "spheroid-standalone table lacks its two rows"; cat "$WORK/ss/table.md"; }
[ -s "$WORK/ss/spheroid-standalone.png" ] || fail "spheroid-standalone figure missing"
echo "ok: spheroid-standalone quick mode"

# The matched-controls composite job on a 16^3 box: NETWORK_OPTIONS reach the voided control
# too, the three conditions finish and the table has the active row.
OUT="$WORK/cc" NETWORK_OPTIONS="-box_side 16 -options_file $top/options/network-cut-fibers.opts" \
  bash "$top/jobs/composite.sh" 1xR3 solid 1 2 0.01 -spheroid_prerelax_time 0.5 -pretreat_time 1 \
  -pretreat_record_interval 0.5 -stage_max_iterations 2000 >"$WORK/cc.log" 2>&1 || { fail "composite job"; tail -5 "$WORK/cc.log"; }
for condition in voided passive active; do
  /usr/bin/python3 -c "import h5py,sys; f=h5py.File(sys.argv[1]); assert f.attrs['complete'] == 1 and '-network_cut_fibers true' in f.attrs['options'].decode() and f['network'].attrs['L'] == 16" \
    "$WORK/cc/$condition-r0000.h5" || fail "composite job: $condition is not a complete 16^3 cut-fiber run"
done
grep -q "^| active | 1 | -[0-9.e-]* | -\?[0-9]" "$WORK/cc.log" || { fail "composite job: no table row with the active sigma(0) < 0 and a G(0.01)"; tail -5 "$WORK/cc.log"; }
echo "ok: composite job with its matched controls"
finish
