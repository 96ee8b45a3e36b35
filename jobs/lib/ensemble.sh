# shellcheck shell=bash
# What every figure job shares (sourced by jobs/fig*.sh and jobs/table*.sh, not run itself).
#
# A figure job names the conditions (scenes) its panels need and the analysis that draws
# them. Each condition is M realisations of one scene, run by one `mpiexec -n N spherofiber-run
# ... -realizations M` into its own directory; a rank takes the next realisation when it is free,
# and a realisation's seed depends on -seed and its index only, so the numbers do not depend on N.
# Conditions shared by several figures (the intact network, the 8xR3 composites, ...) live in
# one place and run once. Everything resumes: a finished realisation is skipped, an unfinished
# one continues from its file, a failed one is reported and the others go on.
#
# Options of every job:
#   --quick        smoke mode: M = 2, each geometry in the smallest box that holds it
#                  (20, 24 or 28 instead of 32), 0.5 t0 pre-relaxation, 1 t0 pretreatment,
#                  shear to 0.015, every composite stage capped at 2000 FIRE iterations
#                  (500 in the issue-22 studies' own conditions), the toy's force criterion at 1e-6
#   -m M           realisations per condition (default 100, as in the paper; a job may set
#                  DEFAULT_M before sourcing this file: the issue-22 studies use 8; quick: 2)
#   -n N           MPI ranks (default: the number of cores)
#   --runs DIR     condition directories (default runs/ensemble; quick: runs/quick)
#   --out DIR      figures and summaries (default DIR-of-runs/figures); each finished realisation's
#                  summary goes to OUT/realisations/<condition>/rNNNN.json while its condition runs
#                  (every SUMMARY_INTERVAL seconds, default 300, and at its end;
#                  analysis/realisation_summary.py: commit these, they outlive the run files)
#   --redraw       run nothing: draw the figure from the summaries in OUT/realisations alone
#   --states S     spheroid states to run: "solid fluid" (default), "solid" or "fluid"; the
#                  other state's conditions are left out of the job and its figure
#   --gamma-max G  shear to G (default: each scene's own, 0.5 or the toy's 0.1; quick: 0.015)
#   --network-options FILE    an options file added to every run: a network reading such as
#                  options/network-paper-modulus.opts (repeatable)
#   --composite-options FILE  an options file added to the composite runs only, such as
#                  options/spheroid-from-bulk.opts (repeatable)
#                  With either, the default --runs directory is named after the files, and a
#                  runs directory made with other files is refused (its conditions would mix).
# Environment: SPHEROFIBER_RUN (default build/app/spherofiber-run). A job that reads an environment
# variable of its own sets COMMAND_ENV (e.g. "FINITE_SIZE_BOXES='48 64'") before sourcing this file,
# so the command recorded with the summaries says it.
set -euo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
cd "$top"
JOB=$(basename "$0" .sh)
COMMAND="${COMMAND_ENV:+$COMMAND_ENV }jobs/$JOB.sh${*:+ $(printf '%q ' "$@")}"
COMMAND=${COMMAND% }
QUICK=0 REDRAW=0 M="" RANKS=$(nproc) RUNS="" OUT="" GAMMA_MAX="" STATES="solid fluid"
NETWORK_EXTRA=() COMPOSITE_EXTRA=() READING=""
extra_options() { # option file: checks that the file can be read
  [ -r "$2" ] && [ -f "$2" ] || { echo "$JOB: $1 needs a readable options file, got '$2'" >&2; exit 2; }
}
while [ $# -gt 0 ]; do
  case $1 in
    --network-options) extra_options "$1" "${2:-}"; NETWORK_EXTRA+=(-options_file "$2"); READING+="+$(basename "$2" .opts)"; shift ;;
    --composite-options) extra_options "$1" "${2:-}"; COMPOSITE_EXTRA+=(-options_file "$2"); READING+="+$(basename "$2" .opts)"; shift ;;
    --quick) QUICK=1 ;;
    --redraw) REDRAW=1 ;;
    -m) M=$2; shift ;;
    -n) RANKS=$2; shift ;;
    --runs) RUNS=$2; shift ;;
    --out) OUT=$2; shift ;;
    --gamma-max) GAMMA_MAX=$2; shift ;;
    --states) STATES=$2; shift ;;
    -h|--help) sed -n '/^# Options of every job/,/^# Environment/p' "$top/jobs/lib/ensemble.sh"; exit 0 ;;
    *) echo "$JOB: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
  shift
done
# Snapshots (ParaView files, Figs. 1, S2, S6, S9): gamma = 0, SNAPSHOT_MID when below the last
# strain, and the last strain (--gamma-max, or the scene's own SCENE_GAMMA_MAX).
SCENE_GAMMA_MAX=0.5
# QUICK_SHORT: what a study job (issue 22) adds to its own composite conditions, those no figure
# shares: in quick mode their stages are capped at 500 FIRE iterations instead of 2000, so that
# the studies add little to the quick run of every job.
QUICK_SHORT=()
if [ "$QUICK" = 1 ]; then
  : "${M:=2}" "${RUNS:=runs/quick${READING}}" "${GAMMA_MAX:=0.015}"
  SNAPSHOT_MID=0.01
  QUICK_SHORT=(-stage_max_iterations 500)
else
  : "${M:=${DEFAULT_M:-100}}" "${RUNS:=runs/ensemble${READING}}"
  SNAPSHOT_MID=0.03
fi
[[ $M =~ ^[1-9][0-9]*$ ]] || { echo "$JOB: -m needs a positive integer, got '$M'" >&2; exit 2; }
for state in $STATES; do
  [[ $state =~ ^(solid|fluid)$ ]] || { echo "$JOB: --states takes solid and/or fluid, got '$state'" >&2; exit 2; }
done
[[ $RANKS =~ ^[1-9][0-9]*$ ]] || { echo "$JOB: -n needs a positive integer, got '$RANKS'" >&2; exit 2; }
: "${OUT:=$RUNS/figures}"
STORE=$OUT/realisations
CONDITIONS=() ALSO_DRAWN=() FAILED=()
if [ "$REDRAW" = 1 ]; then
  echo "[$JOB] redrawing from the summaries in $STORE"
else
  RUN=${SPHEROFIBER_RUN:-build/app/spherofiber-run}
  [ -x "$RUN" ] || { echo "$JOB: $RUN is not an executable (build first: bash jobs/setup.sh)" >&2; exit 2; }
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
  mkdir -p "$RUNS" "$STORE"
  # The commands that made the summaries, for the report.
  grep -qxF "$COMMAND" "$STORE/commands" 2>/dev/null || echo "$COMMAND" >>"$STORE/commands"
  # The extra options files a runs directory was made with ("loop_cut": none, the default reading), kept in the directory.
  reading=${READING#+}
  reading=${reading:-loop_cut}
  if [ -s "$RUNS/reading" ] && [ "$(cat "$RUNS/reading")" != "$reading" ]; then
    echo "$JOB: $RUNS was made with the options '$(cat "$RUNS/reading")', not '$reading': pass another --runs" >&2
    exit 2
  fi
  echo "$reading" >"$RUNS/reading"
  run_help=$("$RUN" -help 2>/dev/null)
  build=$(sed -n 's/^spherofiber-run built from //p' <<<"$run_help")
  # A build older than -print_options (a pinned one) runs every realisation not finished in $RUNS.
  PRINTS_OPTIONS=0
  grep -q -- "-print_options" <<<"$run_help" && PRINTS_OPTIONS=1
  echo "[$JOB] $M realisation(s) per condition on $RANKS rank(s) by $RUN (build ${build:-not named}), runs in $RUNS, figures in $OUT$([ "$QUICK" = 1 ] && echo ' (quick mode)')"
fi

# Box side of a geometry: the paper's 32, or in quick mode the smallest that holds its cavities.
box_of() {
  [ "$QUICK" = 1 ] || { echo 32; return; }
  case $1 in *R4.77) echo 24 ;; *R6) echo 28 ;; *) echo 20 ;; esac
}
shrink() { # geometry: SHRINK holds what quick mode changes in every scene of it
  SHRINK=()
  [ "$QUICK" = 1 ] && SHRINK=(-box_side "$(box_of "$1")")
  return 0
}

summarise() { # condition: its finished realisations into the store
  /usr/bin/python3 analysis/realisation_summary.py --runs "$RUNS" --store "$STORE" --conditions "$1" >>"$RUNS/$1/log" 2>&1
}
# The spherofiber-run calls a condition needs (analysis/realisation_plan.py): none for a stored
# realisation; a realisation whose pretreatment source file is missing pretreats itself.
plan_realisations() { # condition options...
  local name=$1 options plan
  shift
  # Bad options: run as given, and the run reports them in its log.
  [ "$PRINTS_OPTIONS" = 1 ] && options=$("$RUN" "$@" -print_options 2>/dev/null) || { echo "main -"; return 0; }
  plan=$(/usr/bin/python3 analysis/realisation_plan.py --store "$STORE" --condition "$name" <<<"$options" 2>&1) || { echo "refused $plan"; return 0; }
  echo "$plan"
}
run_realisations() { # run-dir skip-list ('-': none) options...: one call over the condition's realisations
  local dir=$1 skip=$2
  shift 2
  [ "$skip" = - ] || set -- "$@" -skip_realizations "$skip"
  mpiexec -n "$RANKS" "$RUN" "$@" >>"$dir/log" 2>&1 </dev/null
}
# condition NAME OPTIONS...: M realisations of the scene into $RUNS/NAME (resumable; those
# summarised in $STORE already are not run again).
condition() {
  local name=$1
  shift
  CONDITIONS+=("$name")
  [ "$REDRAW" = 0 ] || return 0
  local dir=$RUNS/$name
  mkdir -p "$dir"
  echo "[$JOB] $name: $M realisation(s) (progress: tail -f $dir/log)"
  local snapshots
  snapshots=$(awk -v last="${GAMMA_MAX:-$SCENE_GAMMA_MAX}" -v mid="$SNAPSHOT_MID" 'BEGIN { printf "0"; if (mid + 0 < last + 0) printf ",%s", mid; printf ",%s", last }')
  # A long condition is summarised while it runs, so that a lost machine loses at most the
  # realisations of the last interval (run files are renamed into place whole, so the summariser
  # never reads one half-written).
  (
    trap 'kill "$pause" 2>/dev/null; exit 0' TERM
    while :; do
      sleep "${SUMMARY_INTERVAL:-300}" &
      pause=$!
      wait "$pause"
      summarise "$name"
    done
  ) &
  local summariser=$! status=0 call skip k own=()
  local args=("$@" "${NETWORK_EXTRA[@]}" ${GAMMA_MAX:+-shear_gamma_max "$GAMMA_MAX"} -snapshot_strains "$snapshots" -realizations "$M" -scene_name "$name" -output "$dir/run.h5")
  for ((k = 0; k < ${#args[@]}; k++)); do
    if [ "${args[k]}" = -pretreated_from ]; then k=$((k + 1)); else own+=("${args[k]}"); fi
  done
  while read -r call skip; do
    case $call in
      summarised) [ "$skip" = 0 ] || echo "[$JOB] $name: $skip realisation(s) summarised in $STORE already, not run again" ;;
      main) run_realisations "$dir" "$skip" "${args[@]}" || status=$? ;;
      self) run_realisations "$dir" "$skip" "${own[@]}" || status=$? ;;
      *) echo "[$JOB] $name: $skip" >&2 && status=2 ;;
    esac
  done < <(plan_realisations "$name" "${args[@]}")
  kill "$summariser" 2>/dev/null
  wait "$summariser" 2>/dev/null || true
  summarise "$name" || status=1
  if [ "$status" = 0 ]; then
    echo "[$JOB] $name: done"
  else
    FAILED+=("$name")
    echo "[$JOB] $name: FAILED, some realisations did not finish:"
    { grep -h "FAILED\|error" "$dir/log" || true; } | tail -3 | sed 's/^/    /'
  fi
}

# The catalogue of conditions. The same realisation index gives the same network (and the
# same cavities) in every condition of one geometry: the matched controls of the paper.
intact() { # [geometry whose box to use: only matters in quick mode]
  local name=intact
  [ "$QUICK" = 1 ] && name=intact-L$(box_of "${1:-1xR3}")
  shrink "${1:-1xR3}"
  condition "$name" -options_file options/intact.opts "${SHRINK[@]}"
}
voided() { # geometry [tag options...]: the tag and its options as for spheroids
  local geometry=$1 tag=${2:-}
  shift $(($# < 2 ? $# : 2))
  shrink "$geometry"
  condition "voided-$geometry${tag:+-$tag}" -options_file options/intact.opts -options_file "options/cavities-$geometry.opts" "${SHRINK[@]}" "$@"
}
# spheroids STATE LINKERS GEOMETRY [TAG OPTIONS...]: the composite. An active condition, and a
# tagged passive one (a protocol variant), start from the pretreated state of the untagged passive
# condition when that has run, a tagged active variant (prestress, contraction or protocol scan)
# otherwise from the untagged active one's: the pretreatment is overdamped dynamics with fixed rest
# lengths, independent of the linker activity, l_aim, q, the FIRE variant and the FIRE
# reconnection cadence, so it is done once (the result does not depend on where it comes from, see
# tests/cli/composite_resume.sh). A tag word L<n> names another box (options/box-L<n>.opts):
# another network, so "untagged" means "with the same box words only" there
# (solid-active-1xR6-L48 from solid-passive-1xR6-L48, which pretreats itself).
spheroids() {
  local state=$1 linkers=$2 geometry=$3 tag=${4:-}
  shift $(($# < 4 ? $# : 4))
  [[ " $STATES " == *" $state "* ]] || return 0
  local name=$state-$linkers-$geometry${tag:+-$tag} from=() source word box=""
  for word in ${tag//-/ }; do if [[ $word =~ ^L[0-9]+$ ]]; then box+=${box:+-}$word; fi; done
  local base=$geometry${box:+-$box}
  for source in "$RUNS/$state-passive-$base" ${tag:+"$RUNS/$state-active-$base"}; do
    [ "$source" != "$RUNS/$name" ] || continue
    if { [ "$linkers" = active ] || [ "$tag" != "$box" ]; } && ls "$source"/*.h5 >/dev/null 2>&1; then
      from=(-pretreated_from "$source/run.h5")
      break
    fi
  done
  local quick=()
  [ "$QUICK" = 1 ] && quick=(-spheroid_prerelax_time 0.5 -pretreat_time 1 -pretreat_record_interval 0.5 -stage_max_iterations 2000)
  shrink "$geometry"
  condition "$name" -options_file options/composite.opts -options_file "options/cavities-$geometry.opts" \
    -options_file "options/spheroid-$state.opts" -options_file "options/linkers-$linkers.opts" \
    "${SHRINK[@]}" "${quick[@]}" "${from[@]}" "${COMPOSITE_EXTRA[@]}" "$@"
}
# matched_controls GEOMETRY...: per geometry, the voided control and each state's passive and active
# spheroids; realisation i of the three shares its network, so G - G_pass is formed per
# realisation (analysis/laws.py).
matched_controls() {
  local geometry state
  for geometry in "$@"; do
    voided "$geometry"
    for state in solid fluid; do
      spheroids "$state" passive "$geometry"
      spheroids "$state" active "$geometry"
    done
  done
}
# eight_spheroids: Fig. 2's conditions (also Fig. S11's): the intact network, the eight-void
# reference and eight solid- or fluid-like R = 3 spheroids with active linkers.
eight_spheroids() {
  intact 8xR3
  voided 8xR3
  spheroids solid active 8xR3
  spheroids fluid active 8xR3
}
toy() { # inclusion (floppy|rigid) linkers (noncontractile|active)
  local quick=() SCENE_GAMMA_MAX=0.1 # options/toy-control.opts
  [ "$QUICK" = 1 ] && quick=(-relax_force_sq_atol 1e-6)
  shrink 1xR6
  condition "toy-$1-$2" -options_file "options/toy-$1-$2.opts" -options_file options/solver-fire-toy.opts "${SHRINK[@]}" "${quick[@]}"
}

# drawn_with NAME...: conditions another job runs that this figure also draws where the store
# holds them (this job neither runs nor waits for them).
drawn_with() {
  ALSO_DRAWN+=("$@")
}

# analyse: draws the job's figure from its conditions, then reports failures (exit 1).
analyse() {
  local runs=()
  [ "$REDRAW" = 1 ] || runs=(--runs "$RUNS")
  /usr/bin/python3 analysis/figures.py "$JOB" --store "$STORE" "${runs[@]}" --out "$OUT" --conditions "${CONDITIONS[@]}" \
    --also "${ALSO_DRAWN[@]}" || FAILED+=("analysis")
  if [ ${#FAILED[@]} -gt 0 ]; then
    echo "[$JOB] incomplete: ${FAILED[*]} (rerun the same command to resume)"
    exit 1
  fi
  echo "[$JOB] complete: $OUT/$JOB.png, .pdf and $OUT/$JOB.json"
}
