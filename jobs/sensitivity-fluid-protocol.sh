#!/usr/bin/env bash
# Issue 22, sensitivity: the Fig. 3 fluid-like condition with the lowest linker aim length
# (1 x R4.77, active, l_aim = 0.02) relaxed two other ways, each with its matched controls, against
# ours (reconnection attempts every 100 FIRE iterations, FIRE's per-node power test):
#   reconnect1000  the paper's cadence, -fire_reconnect_interval 1000 (the attempts during the
#                  FIRE stages; they happen only while linkers shorten, so a passive control is
#                  the same run at either cadence and this variant shares ours). With it, collapsing
#                  edges invalidate linkers faster than they are reconnected and a stage may never
#                  meet the criterion (docs/design/composite.md), so its stages are capped at
#                  200 000 FIRE iterations instead of the default 2 000 000 (every stage of ours
#                  to gamma = 0.015 ended within 5 000-119 000 in the runs measured, see
#                  docs/design/figure-jobs.md); a capped stage is recorded as DIVERGED_MAXITS
#                  and the report's "stages ended by the criterion" leaves that realisation out;
#   fire2          the literal FIRE 2.0, -relax_fire_local_power false (the global power test),
#                  active and its own passive control.
# The voided control is the same for every variant (a fiber scene: plain FIRE, no reconnections).
# The report (analysis/sensitivity.py) gives per variant G(0.01), sigma(0), G - G_pass and the passive
# control's E_FB(0.01) (a stalled passive relaxation ends above ours on the same network), the
# differences against ours paired per realisation with bootstrap 95 % intervals, and whether the
# fluid-like phenomenology changes. Default M = 8 (issue 22: M >= 8).
# Usage: jobs/sensitivity-fluid-protocol.sh [--quick] [-m M] [-n N] [--runs DIR] [--out DIR] [--gamma-max G]; see jobs/lib/ensemble.sh.
# shellcheck disable=SC2034 # read by jobs/lib/ensemble.sh
DEFAULT_M=8
. "$(dirname "$0")/lib/ensemble.sh"
voided 1xR4.77
spheroids fluid passive 1xR4.77
spheroids fluid active 1xR4.77 aim0.02 -linker_aim_length 0.02
cap=(-stage_max_iterations 200000)
[ "$QUICK" = 0 ] || cap=("${QUICK_SHORT[@]}")
spheroids fluid active 1xR4.77 aim0.02-reconnect1000 -linker_aim_length 0.02 -fire_reconnect_interval 1000 "${cap[@]}"
spheroids fluid passive 1xR4.77 fire2 -relax_fire_local_power false "${QUICK_SHORT[@]}"
spheroids fluid active 1xR4.77 aim0.02-fire2 -linker_aim_length 0.02 -relax_fire_local_power false "${QUICK_SHORT[@]}"
analyse
