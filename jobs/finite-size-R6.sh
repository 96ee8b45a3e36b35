#!/usr/bin/env bash
# Issue 22, beyond the paper: is the R = 6 amplification a finite-size effect? One R = 6 spheroid,
# solid- and fluid-like, active and passive, with the voided control, in the paper's L = 32 box
# (the conditions of jobs/fig4-radius.sh, run once) and in larger boxes, L = 48 by default:
# options/box-L<L>.opts (H = L - 2 and V_norm = H^3 follow from L in the code; the file says how).
# Realisation i of voided, passive and active shares its network within one box; the boxes have
# different networks. The report (analysis/finite_size.py) gives per L |sigma|/phi^(2/3) and the
# paired G - G_pass, literal and rescaled to the L = 32 box (what a dilute inclusion keeps
# constant), against the small-R values of Fig. 4 when they are summarised.
# Default M = 8 (issue 22: M >= 8).
# Usage: [FINITE_SIZE_BOXES="48 64"] jobs/finite-size-R6.sh [--quick] [-m M] [-n N] [--runs DIR] [--out DIR] [--gamma-max G];
#        see jobs/lib/ensemble.sh. FINITE_SIZE_BOXES: the larger box sides (default 48), each
#        with its options/box-L<L>.opts. Quick mode runs the R = 6 geometry in its quick box (28)
#        and a box side 28 + (L - 32)/4 for each L (32 for 48, 36 for 64), tagged with that side,
#        its composite stages capped at 500 FIRE iterations (QUICK_SHORT, jobs/lib/ensemble.sh).
#        --redraw also draws every larger box whose summaries are in the store.
top=$(cd "$(dirname "$0")/.." && pwd)
boxes=${FINITE_SIZE_BOXES:-48}
for side in $boxes; do
  if ! [[ $side =~ ^[1-9][0-9]*$ ]] || [ "$side" -le 32 ] || [ ! -r "$top/options/box-L$side.opts" ]; then
    echo "finite-size-R6: FINITE_SIZE_BOXES takes box sides above 32 with an options/box-L<side>.opts, got '$side'" >&2
    exit 2
  fi
done
# shellcheck disable=SC2034 # read by jobs/lib/ensemble.sh
[ -z "${FINITE_SIZE_BOXES:-}" ] || COMMAND_ENV="FINITE_SIZE_BOXES='$boxes'"
# shellcheck disable=SC2034 # read by jobs/lib/ensemble.sh
DEFAULT_M=8
. "$(dirname "$0")/lib/ensemble.sh"
# tag and options of each box: the paper's (untagged, shared with Fig. 4), then the larger ones.
tags=("") box_options=("")
for side in $boxes; do
  if [ "$QUICK" = 1 ]; then
    quick_side=$(($(box_of 1xR6) + (side - 32) / 4))
    tags+=("L$quick_side") box_options+=("-box_side $quick_side")
  else
    tags+=("L$side") box_options+=("-options_file options/box-L$side.opts")
  fi
done
if [ "$REDRAW" = 1 ]; then # every box the store holds
  for dir in "$STORE"/voided-1xR6-L*; do
    if [ -d "$dir" ] && [[ " ${tags[*]} " != *" ${dir##*-} "* ]]; then tags+=("${dir##*-}") box_options+=(""); fi
  done
fi
for k in "${!tags[@]}"; do
  read -ra options <<<"${box_options[$k]}"
  voided 1xR6 "${tags[$k]}" "${options[@]}"
  short=()
  [ -z "${tags[$k]}" ] || short=("${QUICK_SHORT[@]}") # the study's own conditions only (Fig. 4 shares the others)
  for state in solid fluid; do
    spheroids "$state" passive 1xR6 "${tags[$k]}" "${options[@]}" "${short[@]}"
    spheroids "$state" active 1xR6 "${tags[$k]}" "${options[@]}" "${short[@]}"
  done
done
# the small-R values the R = 6 box trend is read against (Fig. 4's conditions)
for geometry in 1xR3 1xR3.78 1xR4.77; do
  drawn_with "voided-$geometry" {solid,fluid}-{passive,active}-"$geometry"
done
analyse
