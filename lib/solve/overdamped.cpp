#include "solve/overdamped.hpp"

#include <algorithm>
#include <string>

#include "core/error.hpp"
#include "solve/overdamped_ts.hpp"

namespace sf {

PetscErrorCode advance_overdamped(Energy &energy, const OverdampedSpec &spec, long steps, OverdampedStats *stats)
{
  if (!(spec.dt > 0)) throw InputError("overdamped time step dt = " + std::to_string(spec.dt) + " must be positive");
  if (!(spec.mu > 0)) throw InputError("overdamped mobility mu = " + std::to_string(spec.mu) + " must be positive");
  if (spec.use_ts) return advance_overdamped_ts(energy, spec.mu, spec.dt, steps * spec.dt, stats);
  Vec x, g;
  PetscLogDouble t0, t1;
  PetscFunctionBeginUser;
  PetscCall(PetscTime(&t0));
  PetscCall(energy.create_vector(&x));
  PetscCall(VecDuplicate(x, &g));
  PetscCall(energy.gather(x));
  PetscReal e;
  PetscCall(energy.objective_gradient(x, &e, g));
  *stats = OverdampedStats{steps, e, e, 0.0, 0.0};
  for (long n = 0; n < steps; ++n) {
    PetscCall(VecAXPY(x, -spec.mu * spec.dt, g));
    PetscReal next;
    PetscCall(energy.objective_gradient(x, &next, g)); // also leaves positions() at x
    stats->max_increase = std::max(stats->max_increase, next - e);
    e = next;
  }
  stats->energy_end = e;
  PetscCall(VecDestroy(&x));
  PetscCall(VecDestroy(&g));
  PetscCall(PetscTime(&t1));
  stats->seconds = t1 - t0;
  PetscFunctionReturn(0);
}

} // namespace sf
