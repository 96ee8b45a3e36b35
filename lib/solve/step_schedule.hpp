#pragma once
// The schedule of an overdamped run with topology sweeps (the standalone tissue dynamics and the
// composite's pretreatment): steps from `first` to `total` in chunks that end at every multiple
// of `sweep_every` (then the sweep) and of `record_every` and at `total` (then the record).
#include <petscsys.h>

#include <functional>

namespace sf {

struct StepSchedule {
  long total = 0, sweep_every = 1, record_every = 1;
};

// advance(step, chunk) steps from `step`; sweep(step) and record(step) run at the end of a
// chunk, the sweep first. A resumed run passes the step it reached as `first`.
PetscErrorCode run_step_schedule(const StepSchedule &schedule, long first, const std::function<PetscErrorCode(long, long)> &advance,
                                 const std::function<PetscErrorCode(long)> &sweep, const std::function<PetscErrorCode(long)> &record);

} // namespace sf
