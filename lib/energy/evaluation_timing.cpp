#include "energy/evaluation_timing.hpp"

#include <algorithm>

namespace sf {

PetscErrorCode best_evaluation_seconds(Energy &energy, int batches, int per_batch, double *seconds)
{
  Vec x, g;
  PetscReal f;
  PetscFunctionBeginUser;
  PetscCall(energy.create_vector(&x));
  PetscCall(VecDuplicate(x, &g));
  PetscCall(energy.gather(x));
  *seconds = 1e300;
  for (int batch = 0; batch < batches; ++batch) {
    PetscLogDouble t0, t1;
    PetscCall(PetscTime(&t0));
    for (int i = 0; i < per_batch; ++i) PetscCall(energy.objective_gradient(x, &f, g));
    PetscCall(PetscTime(&t1));
    *seconds = std::min(*seconds, (t1 - t0) / per_batch);
  }
  PetscCall(VecDestroy(&x));
  PetscCall(VecDestroy(&g));
  PetscFunctionReturn(0);
}

} // namespace sf
