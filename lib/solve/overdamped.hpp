#pragma once
// Deterministic overdamped dynamics dr/dt = -mu dE/dr of the free nodes (paper, pretreatment:
// dt = 0.005 t0, no Brownian forcing), integrated by forward Euler:
//   r_{n+1} = r_n - mu dt grad E(r_n).
// Forward Euler is the scheme of the published 3D vertex codes and needs one gradient per
// step; for mu dt below 2 / (largest Hessian eigenvalue) every step lowers E (gradient descent
// with a fixed step), which tests check. Topology changes happen between calls: advance()
// works on the Energy it is given, so a rebuilt Energy is simply passed to the next call.
#include <petscsys.h>

#include "energy/energy.hpp"

namespace sf {

struct OverdampedSpec {
  double dt = 0.005;   // time step (t0); with use_ts the initial step of each call
  double mu = 1.0;     // mobility
  bool use_ts = false; // integrate with a PETSc TS (-overdamped_ts_*, solve/overdamped_ts) instead
};

struct OverdampedStats {
  long steps = 0;
  double energy_start = 0, energy_end = 0;
  double max_increase = 0; // largest E_{n+1} - E_n over the steps (> 0 flags a too-large dt)
  double seconds = 0;
};

// Advances `steps` forward-Euler steps from energy.positions() and leaves the result there;
// with spec.use_ts, integrates the same time span steps * dt with the TS instead (stats.steps
// then counts the TS's steps).
PetscErrorCode advance_overdamped(Energy &energy, const OverdampedSpec &spec, long steps, OverdampedStats *stats);

} // namespace sf
