#include "solve/step_schedule.hpp"

#include <algorithm>

namespace sf {

PetscErrorCode run_step_schedule(const StepSchedule &s, long first, const std::function<PetscErrorCode(long, long)> &advance,
                                 const std::function<PetscErrorCode(long)> &sweep, const std::function<PetscErrorCode(long)> &record)
{
  PetscFunctionBeginUser;
  for (long step = first; step < s.total;) {
    const long chunk = std::min({s.sweep_every - step % s.sweep_every, s.record_every - step % s.record_every, s.total - step});
    PetscCall(advance(step, chunk));
    step += chunk;
    if (step % s.sweep_every == 0) PetscCall(sweep(step));
    if (step % s.record_every == 0 || step == s.total) PetscCall(record(step));
  }
  PetscFunctionReturn(0);
}

} // namespace sf
