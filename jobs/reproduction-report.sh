#!/usr/bin/env bash
# The reproduction report: runs every figure and table job with the same options (shared
# conditions run once; everything resumes), then writes our numbers beside the paper's into
# REPORT (default docs/reports/reproduction.md; quick mode: <runs>/reproduction.md), keeping the
# hand-written discussion outside the generated part. A failed job is reported and the others go on.
# Usage: jobs/reproduction-report.sh [--quick] [-m M] [-n N] [--runs DIR] [--out DIR] [--gamma-max G] [--states S]
#                                    [--jobs "JOB..."] [--report REPORT]
# --jobs restricts the run to some jobs (default: all twenty); the report shows what exists.
set -uo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
cd "$top" || exit 1
all_jobs=(table1-prestress fig1-deformation fig2-large-strain fig3-single-spheroid fig4-radius fig5-multiple
  figS1-translation-maps figS2-prestress-snapshots figS3-toy-model figS4-linker-lability-sigma figS5-cell-layers
  figS6-pretension-single figS7-lability-radius figS8-aggregated-dispersed figS9-pretension-multiple
  figS10-lability-number figS11-large-strain-forces figS12-voided-networks figS13-nonaffinity-energy
  figS14-linker-contraction)
args=() report="" quick=0 runs="" jobs=("${all_jobs[@]}") chosen=""
while [ $# -gt 0 ]; do
  case $1 in
    --report) report=$2; shift ;;
    --jobs) read -ra jobs <<<"$2"; chosen=" --jobs \"$2\""; shift
      for job in "${jobs[@]}"; do [[ " ${all_jobs[*]} " == *" $job "* ]] || { echo "reproduction-report: unknown job '$job'" >&2; exit 2; }; done ;;
    --quick) quick=1; args+=("$1") ;;
    --runs) runs=$2; args+=("$1" "$2"); shift ;;
    -m|-n|--out|--gamma-max|--states) args+=("$1" "$2"); shift ;;
    *) echo "reproduction-report: unknown argument '$1'" >&2; exit 2 ;;
  esac
  shift
done
[ -n "$runs" ] || runs=$([ "$quick" = 1 ] && echo runs/quick || echo runs/ensemble)
out=$runs/figures
for ((k = 0; k < ${#args[@]}; ++k)); do [ "${args[k]}" = --out ] && out=${args[k + 1]}; done
[ -n "$report" ] || report=$([ "$quick" = 1 ] && echo "$runs/reproduction.md" || echo docs/reports/reproduction.md)
failed=()
for job in "${jobs[@]}"; do
  bash "jobs/$job.sh" "${args[@]}" || failed+=("$job")
done
/usr/bin/python3 analysis/report.py "$out" "$report" --command "jobs/reproduction-report.sh ${args[*]}$chosen" || failed+=(report)
if [ ${#failed[@]} -gt 0 ]; then echo "reproduction-report: incomplete: ${failed[*]}"; exit 1; fi
echo "reproduction-report: complete: $report"
