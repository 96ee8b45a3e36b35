#include "solve/solver_types.hpp"

#include "solve/fire.hpp"
#include "solve/shifted_newton.hpp"

namespace sf {

PetscErrorCode RegisterSolverTypes()
{
  PetscFunctionBegin;
  PetscCall(RegisterFireTao());
  PetscCall(RegisterShiftedNewtonTao());
  PetscFunctionReturn(0);
}

} // namespace sf
