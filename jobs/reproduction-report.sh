#!/usr/bin/env bash
# The reproduction report: runs every figure and table job with the same options (shared
# conditions run once; everything resumes; each finished realisation's summary lands in
# OUT/realisations as its condition ends), then writes REPORT whole from those summaries
# (analysis/report.py). A failed job is reported and the others go on.
# Usage: jobs/reproduction-report.sh [--quick] [-m M] [-n N] [--runs DIR] [--out DIR] [--gamma-max G] [--states S]
#                                    [--large-m M] [--jobs "JOB..."] [--report REPORT] [--redraw]
# Defaults: OUT docs/figures/reproduction and REPORT docs/reports/reproduction.md (quick mode:
# <runs>/figures and <runs>/reproduction.md).
# --redraw     runs nothing: every figure and the report from the summaries in OUT alone (the
#              one command that regenerates the committed report: jobs/reproduction-report.sh --redraw)
# --gamma-max  cuts the small-strain jobs; the large-strain ones (Figs. 1, 2, S11, S12, S13) then run to
#              their scenes' own gamma = 0.5 with --large-m M realisations (default: -m) into
#              RUNS/large-strain, figures and summaries in OUT/large-strain. Fig. S14 runs both ways:
#              its small-strain ratios and its panel (a) to gamma = 0.5.
# --jobs restricts the run to some jobs (default: all twenty-two); the report shows what exists.
# Jobs: the twenty figure and table jobs of the paper and issue 22's two studies,
# sensitivity-fluid-protocol (the fluid-like low-l_aim condition with the paper's reconnection
# cadence and the literal FIRE 2.0) and finite-size-R6 (R = 6 in larger boxes; FINITE_SIZE_BOXES,
# default "48"), whose default M is 8 (issue 22) unless -m is given.
set -uo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
cd "$top" || exit 1
all_jobs=(table1-prestress fig1-deformation fig2-large-strain fig3-single-spheroid fig4-radius fig5-multiple
  figS1-translation-maps figS2-prestress-snapshots figS3-toy-model figS4-linker-lability-sigma figS5-cell-layers
  figS6-pretension-single figS7-lability-radius figS8-aggregated-dispersed figS9-pretension-multiple
  figS10-lability-number figS11-large-strain-forces figS12-voided-networks figS13-nonaffinity-energy
  figS14-linker-contraction sensitivity-fluid-protocol finite-size-R6)
large_jobs=" fig1-deformation fig2-large-strain figS11-large-strain-forces figS12-voided-networks figS13-nonaffinity-energy "
both_jobs=" figS14-linker-contraction "
args=() report="" quick=0 redraw=0 runs="" out="" gamma_max="" m="" large_m="" jobs=("${all_jobs[@]}")
while [ $# -gt 0 ]; do
  case $1 in
    --report) report=$2; shift ;;
    --jobs) read -ra jobs <<<"$2"; shift
      for job in "${jobs[@]}"; do [[ " ${all_jobs[*]} " == *" $job "* ]] || { echo "reproduction-report: unknown job '$job'" >&2; exit 2; }; done ;;
    --quick) quick=1; args+=("$1") ;;
    --redraw) redraw=1 ;;
    --runs) runs=$2; shift ;;
    --out) out=$2; shift ;;
    --gamma-max) gamma_max=$2; shift ;;
    -m) m=$2; shift ;;
    --large-m) large_m=$2; shift ;;
    -n|--states) args+=("$1" "$2"); shift ;;
    *) echo "reproduction-report: unknown argument '$1'" >&2; exit 2 ;;
  esac
  shift
done
[ -n "$runs" ] || runs=$([ "$quick" = 1 ] && echo runs/quick || echo runs/ensemble)
[ -n "$out" ] || out=$([ "$quick" = 1 ] && echo "$runs/figures" || echo docs/figures/reproduction)
[ -n "$report" ] || report=$([ "$quick" = 1 ] && echo "$runs/reproduction.md" || echo docs/reports/reproduction.md)
[ "$redraw" = 1 ] && args+=(--redraw)
small=(--runs "$runs" --out "$out" ${m:+-m "$m"} ${gamma_max:+--gamma-max "$gamma_max"})
# The large-strain jobs go to their own runs and summaries when the others are cut short (their
# conditions' options differ, so one store cannot hold both), and when such summaries exist.
large=("${small[@]}")
if [ -n "$gamma_max" ] || { [ "$redraw" = 1 ] && [ -d "$out/large-strain/realisations" ]; }; then
  large=(--runs "$runs/large-strain" --out "$out/large-strain" -m "${large_m:-${m:-100}}")
fi
failed=()
for job in "${jobs[@]}"; do
  if [[ $large_jobs == *" $job "* ]]; then
    bash "jobs/$job.sh" "${args[@]}" "${large[@]}" || failed+=("$job")
  else
    bash "jobs/$job.sh" "${args[@]}" "${small[@]}" || failed+=("$job")
  fi
  if [[ $both_jobs == *" $job "* && "${large[*]}" != "${small[*]}" ]]; then
    bash "jobs/$job.sh" "${args[@]}" "${large[@]}" || failed+=("$job (large strain)")
  fi
done
/usr/bin/python3 analysis/report.py "$out" "$report" --command "jobs/reproduction-report.sh --redraw$([ "$quick" = 1 ] && echo " --quick --runs $runs")${out:+ --out $out}" || failed+=(report)
if [ ${#failed[@]} -gt 0 ]; then echo "reproduction-report: incomplete: ${failed[*]}"; exit 1; fi
echo "reproduction-report: complete: $report"
