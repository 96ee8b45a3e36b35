#pragma once
// Shared pieces of this library's own TAO types (fire, snewton); includes TAO's private
// struct, which pins PETSc 3.18.
#include <petsc/private/taoimpl.h>

namespace sf {

// Records an iterate: convergence history, monitors, then the convergence test.
inline PetscErrorCode ReportIterate(Tao tao, PetscReal f, PetscReal gnorm, PetscReal step)
{
  PetscFunctionBegin;
  PetscCall(TaoLogConvergenceHistory(tao, f, gnorm, 0.0, tao->ksp_its));
  PetscCall(TaoMonitor(tao, tao->niter, f, gnorm, 0.0, step));
  PetscUseTypeMethod(tao, convergencetest, tao->cnvP);
  PetscFunctionReturn(0);
}

// Defaults for a solver that stops on gatol alone, unless the user already chose values:
// TAO's max_funcs 4000 and relative grtol would stop it early.
inline void SetGradientSolverDefaults(Tao tao, PetscInt max_it)
{
  if (!tao->max_it_changed) tao->max_it = max_it;
  if (!tao->max_funcs_changed) tao->max_funcs = -1;
  if (!tao->gatol_changed) tao->gatol = 1e-8;
  if (!tao->grtol_changed) tao->grtol = 0.0;
  if (!tao->gttol_changed) tao->gttol = 0.0;
}

} // namespace sf
