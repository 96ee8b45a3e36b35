#!/usr/bin/env bash
# The overdamped pretreatment's integrator (solver study): the paper's fixed-step forward Euler
# (dt = 0.005) against PETSc TS with error control — adaptive Runge-Kutta 3(2) (explicit) and
# Rosenbrock-W (linearly implicit, Jacobian -H) — on a standalone R = 3 solid-like spheroid
# (seed 1) over 2 t0 from its Voronoi cut, without reconnections and with them (a sweep every
# 0.05 t0 whatever the step). Error of the final state against a reference: without reconnections the
# Richardson extrapolation 2 x(dt/32) - x(dt/16) of forward Euler (O(dt^2)); with them the
# trajectories branch at each reconnection, so only energies and event counts are compared,
# against Euler at dt/32. Writes docs/reports/pretreatment-integrators.md. Benchmark, not a test.
# Usage: jobs/bench-pretreatment.sh [output-dir=runs/bench-pretreatment]
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
cd "$top"
out=${1:-runs/bench-pretreatment}
mkdir -p "$out"
run() { # name, options...
  local name=$1; shift
  [ -f "$out/$name.h5" ] && return 0
  build/app/spherofiber-spheroid -spheroid_radius 3 -pretreat_time 2 -pretreat_record_interval 2 -progress 0 \
    -output "$out/$name.h5" "$@" >"$out/$name.log" 2>&1 || echo "$name failed: $(grep -m1 -i error "$out/$name.log")"
}
for topo in fixed reconnecting; do
  interval=10 # sweeps every 10 x 0.005 = 0.05 t0, for every integrator
  [ "$topo" = fixed ] && interval=1000000000
  for dt in 0.01 0.005 0.0025 0.00125 0.0003125 0.00015625; do
    steps=$interval
    [ "$topo" = reconnecting ] && steps=$(/usr/bin/python3 -c "print(round(0.05 / $dt))")
    run "$topo-euler-$dt" -pretreat_reconnect_interval "$steps" -pretreat_dt "$dt"
  done
  for tol in 1e-3 1e-4 1e-5 1e-6; do
    run "$topo-rk3bs-$tol" -pretreat_reconnect_interval "$interval" -spheroid_integrator_ts -overdamped_ts_type rk \
      -overdamped_ts_rk_type 3bs -overdamped_ts_adapt_type basic -overdamped_ts_rtol "$tol" -overdamped_ts_atol "$tol"
    run "$topo-rosw-$tol" -pretreat_reconnect_interval "$interval" -spheroid_integrator_ts -overdamped_ts_type rosw \
      -overdamped_ts_adapt_type basic -overdamped_ts_rtol "$tol" -overdamped_ts_atol "$tol"
  done
done
/usr/bin/python3 analysis/pretreatment_integrators.py "$out" >docs/reports/pretreatment-integrators.md
cat docs/reports/pretreatment-integrators.md
