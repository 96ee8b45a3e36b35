#pragma once
// The overdamped dynamics dr/dt = -mu grad E(r) integrated by a PETSc TS with error control,
// for comparison with the paper's fixed-step forward Euler (jobs/bench-pretreatment.sh).
// Options -overdamped_ts_* (default: adaptive Runge-Kutta 3(2), -overdamped_ts_type rk);
// implicit and Rosenbrock types get the Jacobian -mu H from the assembled Hessian.
#include <petscts.h>

#include "energy/energy.hpp"
#include "solve/overdamped.hpp"

namespace sf {

// A TS with this integrator's options prefix and defaults (problem type, type rk), options not
// yet read: advance_overdamped_ts() builds on it, and an application can call TSSetFromOptions
// on it to read and check the -overdamped_ts_* options before a run.
PetscErrorCode create_overdamped_ts(TS *ts);

// Integrates over `duration` from energy.positions() (first step dt) and leaves the result
// there. stats: TS steps taken, energies at both ends, the largest energy rise between two
// accepted steps, wall time.
PetscErrorCode advance_overdamped_ts(Energy &energy, double mu, double dt, double duration, OverdampedStats *stats);

} // namespace sf
