#!/usr/bin/env bash
# Every figure and table job and issue 22's two studies in quick mode (through the
# reproduction-report job, two ranks): each writes its PNG, PDF and JSON summary and the report
# gets its tables; the studies' variants share the pretreatment they should. Then: a removed
# realisation is redone and nothing else is (resume), and a job run on one rank gives the
# files and numbers it gave on two; on a new machine with the summaries but no run files, only
# the unsummarised realisations run.
. "$(dirname "$0")/common.sh"
top=$(cd "$(dirname "$0")/../.." && pwd)
COMPARE="/usr/bin/python3 $top/tests/cli/compare_runs.py"
jobs=$(cd "$top/jobs" && ls table1-*.sh fig*.sh | sed 's/\.sh$//')
[ "$(echo "$jobs" | wc -l)" = 20 ] || fail "expected 20 figure and table jobs, found: $jobs"

bash "$top/jobs/reproduction-report.sh" --quick -n 2 --runs "$WORK/q" >"$WORK/all.log" 2>&1 || { fail "quick reproduction report"; grep -i "fail\|error\|incomplete" "$WORK/all.log" | head; }
studies="sensitivity-fluid-protocol finite-size-R6"
for job in $jobs $studies; do
  for ext in png pdf json; do [ -s "$WORK/q/figures/$job.$ext" ] || fail "$job did not write $job.$ext"; done
done
[ -s "$WORK/q/figures/fig1-deformation-step_0000.xdmf" ] || fail "fig1 wrote no ParaView snapshot"
grep -q "^| prestress scan, solid, passive | -\?[0-9]" "$WORK/q/reproduction.md" || { fail "report lacks a measured Table I row"; head -20 "$WORK/q/reproduction.md"; }
# The studies' rows are measured: both variants' paired differences from ours (no interval at
# M = 2), R = 6 in the quick box (28) and in the quick stand-in of L = 48 (32).
for row in "| paper's cadence (reconnections every 1000 FIRE iterations) | every realisation | 2 (2) |" \
           "| literal FIRE 2.0 (global power test) | every realisation | 2 (2) |" "| solid | 28 | 26 | 17576 | 2 |" "| fluid | 32 | 30 | 27000 | 2 |"; do
  grep -F "$row" "$WORK/q/reproduction.md" | grep -q "(no interval)" \
    || { fail "report lacks a measured row '$row'"; sed -n '/## Sensitivity/,/## Every condition/p' "$WORK/q/reproduction.md"; }
done
# The pretreatment is shared where it is the same run: the literal-FIRE passive control starts
# from ours, the larger box's active run from that box's passive one, which pretreats itself.
pretreated() { /usr/bin/python3 -c "import h5py, sys; o = h5py.File(sys.argv[1], 'r').attrs['options']; print(o.decode().split('-pretreated_from ')[1].split()[0] if b'-pretreated_from' in o else '-')" "$1"; }
[ "$(pretreated "$WORK/q/fluid-passive-1xR4.77-fire2/run-r0000.h5")" = "$WORK/q/fluid-passive-1xR4.77/run.h5" ] || fail "the literal-FIRE passive control did not start from our passive pretreatment"
[ "$(pretreated "$WORK/q/solid-active-1xR6-L32/run-r0000.h5")" = "$WORK/q/solid-passive-1xR6-L32/run.h5" ] || fail "the L32 active run did not start from its own box's passive control"
[ "$(pretreated "$WORK/q/solid-passive-1xR6-L32/run-r0000.h5")" = - ] || fail "the L32 passive control did not pretreat itself"
echo "ok: $(echo "$jobs $studies" | wc -w) jobs drew their figures in quick mode"

# Resume: remove one finished realisation and its summary; the rerun redoes it (bit-identically)
# and nothing else.
cond=$WORK/q/voided-8xR3
cp "$cond/run-r0001.h5" "$WORK/kept.h5"
rm "$cond/run-r0001.h5" "$WORK/q/figures/realisations/voided-8xR3/r0001.json"
before=$(stat -c '%n %Y' "$WORK"/q/*/*.h5 | sort)
sleep 1
bash "$top/jobs/fig2-large-strain.sh" --quick -n 2 --runs "$WORK/q" >"$WORK/again.log" 2>&1 || fail "fig2 rerun"
$COMPARE "$WORK/kept.h5" "$cond/run-r0001.h5" || fail "the redone realisation differs from the first one"
[ "$(stat -c '%n %Y' "$WORK"/q/*/*.h5 | grep -v voided-8xR3/run-r0001 | sort)" = "$(echo "$before" | sort)" ] || fail "the rerun rewrote finished realisations"
echo "ok: the rerun redid only the removed realisation"

# A job killed mid-run (after its first condition finished) completes when restarted, without
# redoing the finished condition.
complete_files() { /usr/bin/python3 -c "import glob, h5py, sys; print(sum(bool(h5py.File(p, 'r').attrs.get('complete', 0)) for p in glob.glob(sys.argv[1] + '/*.h5')))" "$1" 2>/dev/null || echo 0; }
setsid bash "$top/jobs/figS11-large-strain-forces.sh" --quick -n 2 --runs "$WORK/k" >"$WORK/k1.log" 2>&1 &
killed=$!
until [ "$(complete_files "$WORK/k/intact-L20")" = 2 ] || ! kill -0 "$killed" 2>/dev/null; do sleep 0.2; done
kill -KILL -- "-$killed" 2>/dev/null
wait "$killed" 2>/dev/null
first=$(stat -c '%n %Y' "$WORK"/k/intact-L20/*.h5)
sleep 1
bash "$top/jobs/figS11-large-strain-forces.sh" --quick -n 2 --runs "$WORK/k" >"$WORK/k2.log" 2>&1 || { fail "the restarted job did not complete"; tail -5 "$WORK/k2.log"; }
[ "$(stat -c '%n %Y' "$WORK"/k/intact-L20/*.h5)" = "$first" ] || fail "the restarted job redid a finished condition"
for f in "$WORK"/k/*/*.h5; do
  $COMPARE "$f" "$WORK/q/${f#"$WORK"/k/}" || fail "${f#"$WORK"/k/} differs after the kill and restart"
done
echo "ok: a killed job resumed without redoing finished realisations, with the same results"

# One rank against two: same files, same figure numbers.
bash "$top/jobs/figS1-translation-maps.sh" --quick -n 1 --runs "$WORK/n1" >"$WORK/n1.log" 2>&1 || fail "figS1 on one rank"
for f in "$WORK"/n1/*/*.h5; do
  $COMPARE "$f" "$WORK/q/${f#"$WORK"/n1/}" || fail "${f#"$WORK"/n1/} differs between one and two ranks"
done
/usr/bin/python3 - "$WORK/n1/figures/figS1-translation-maps.json" "$WORK/q/figures/figS1-translation-maps.json" <<'PY' || fail "figS1 numbers differ between one and two ranks"
import json, sys
a, b = (json.load(open(p))["numbers"] for p in sys.argv[1:])
sys.exit(0 if a == b else 1)
PY
echo "ok: one rank and two ranks give the same files and numbers"

# A new machine: the committed summaries, but no run files. The rerun runs only the realisation
# whose summary is missing, an active one whose passive source file is gone too, so that it
# pretreats itself; its numbers and the figure's are the first machine's.
fresh=$WORK/fresh
mkdir -p "$fresh/figures/realisations" "$fresh/solid-passive-1xR4.77"
for c in voided-1xR4.77 solid-passive-1xR4.77 solid-active-1xR4.77; do cp -r "$WORK/q/figures/realisations/$c" "$fresh/figures/realisations/"; done
rm "$fresh/figures/realisations/solid-active-1xR4.77/r0001.json"
cp "$WORK/q/solid-passive-1xR4.77/run-r0000.h5" "$fresh/solid-passive-1xR4.77/"
bash "$top/jobs/figS1-translation-maps.sh" --quick -n 2 --runs "$fresh" >"$WORK/fresh.log" 2>&1 || { fail "figS1 on a new machine"; tail -5 "$WORK/fresh.log"; }
[ "$(cd "$fresh" && ls -- */*.h5 | tr '\n' ' ')" = "solid-active-1xR4.77/run-r0001.h5 solid-passive-1xR4.77/run-r0000.h5 " ] \
  || fail "on a new machine the job ran $(cd "$fresh" && ls -- */*.h5 | tr '\n' ' ')(expected the unsummarised realisation only)"
grep -q "solid-passive-1xR4.77: 2 realisation(s) summarised in $fresh/figures/realisations already, not run again" "$WORK/fresh.log" \
  || { fail "the job does not say it skipped the summarised realisations"; cat "$WORK/fresh.log"; }
grep -q "run-r0001.h5\] pretreatment" "$fresh/solid-active-1xR4.77/log" || fail "the realisation without its source file did not pretreat itself"
$COMPARE "$fresh/solid-active-1xR4.77/run-r0001.h5" "$WORK/q/solid-active-1xR4.77/run-r0001.h5" || fail "the rerun realisation differs from the first machine's"
/usr/bin/python3 - "$fresh/figures/figS1-translation-maps.json" "$WORK/q/figures/figS1-translation-maps.json" <<'PY' || fail "figS1 numbers differ on the new machine"
import json, sys
a, b = (json.load(open(p))["numbers"] for p in sys.argv[1:])
sys.exit(0 if a == b else 1)
PY
echo "ok: on a new machine only the unsummarised realisation ran, with the same numbers"
finish
