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
  /usr/bin/python3 -c "import h5py,sys; f=h5py.File(sys.argv[1]); assert f.attrs['complete'] == 1 and '-network_construction cut_every_fiber' in f.attrs['options'].decode() and f['network'].attrs['L'] == 16" \
    "$WORK/cc/$condition-r0000.h5" || fail "composite job: $condition is not a complete 16^3 cut-fiber run"
done
grep -q "^| active | 1 | -[0-9.e-]* | -\?[0-9]" "$WORK/cc.log" || { fail "composite job: no table row with the active sigma(0) < 0 and a G(0.01)"; tail -5 "$WORK/cc.log"; }
echo "ok: composite job with its matched controls"

# Extra options files of the figure jobs, through a stand-in executable that records its
# arguments: the network reading reaches every run, the composite file the composites only;
# a runs directory made with another reading is refused; an unreadable file is refused.
cat >"$WORK/record-run" <<'SH'
#!/usr/bin/env bash
# -help is the job asking which build it runs with; every other call is a run.
[ "$*" = -help ] && { echo "spherofiber-run built from stand-in"; exit 0; }
echo "$*" >>"$(dirname "$0")/calls"
SH
chmod +x "$WORK/record-run"
SPHEROFIBER_RUN="$WORK/record-run" bash "$top/jobs/fig3-single-spheroid.sh" --quick -n 1 --runs "$WORK/r" --states solid \
  --network-options "$top/options/network-paper-modulus.opts" --composite-options "$top/options/spheroid-from-bulk.opts" >"$WORK/r.log" 2>&1
[ "$(grep -c . "$WORK/calls")" = 6 ] || { fail "fig3 with extra options: expected 6 runs (intact, voided, 4 solid composites)"; cat "$WORK/calls"; }
grep -q "by $WORK/record-run (build stand-in)" "$WORK/r.log" || { fail "the job's start line does not name the executable and its build"; head -2 "$WORK/r.log"; }
[ "$(grep -c "network-paper-modulus.opts" "$WORK/calls")" = 6 ] || fail "the network reading did not reach every run"
[ "$(grep -c "spheroid-from-bulk.opts" "$WORK/calls")" = 4 ] || fail "the composite options did not reach exactly the 4 composites"
grep "spheroid-from-bulk.opts" "$WORK/calls" | grep -vq "options/composite.opts" && fail "the composite options reached a run that is not a composite"
SPHEROFIBER_RUN="$WORK/record-run" bash "$top/jobs/fig3-single-spheroid.sh" --quick -n 1 --runs "$WORK/r" >"$WORK/r2.log" 2>&1
[ $? = 2 ] && grep -q "was made with the options 'network-paper-modulus+spheroid-from-bulk', not 'loop_cut'" "$WORK/r2.log" \
  || { fail "a runs directory of another reading was not refused"; cat "$WORK/r2.log"; }
bash "$top/jobs/fig3-single-spheroid.sh" --quick --network-options "$WORK/missing.opts" >"$WORK/r3.log" 2>&1
[ $? = 2 ] && grep -q "needs a readable options file" "$WORK/r3.log" || { fail "an unreadable options file was not refused"; cat "$WORK/r3.log"; }
echo "ok: the figure jobs' extra options files"
finish
