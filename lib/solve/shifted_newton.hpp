#pragma once
// Newton's method with an adaptive diagonal shift (Levenberg–Marquardt style) and exact sparse
// Cholesky solves, as TAO type "snewton": each iteration factors H + mu I with CHOLMOD,
// raising mu until the factorisation succeeds (H + mu I positive definite) and the step is
// accepted. Meant for the fiber network, whose Hessian is singular (floppy and quartic
// bending modes) and indefinite away from minima, where truncated CG stalls (docs/design/solvers.md).
// Options -tao_snewton_*; see docs/design/solvers.md.
#include <petsctao.h>

namespace sf {

// Registers TAO type "snewton" (TaoRegister). Idempotent; call after PetscInitialize.
PetscErrorCode RegisterShiftedNewtonTao();

struct ShiftedNewtonStats {
  PetscInt factorizations = 0;        // numeric Cholesky factorisations attempted
  PetscInt indefinite = 0;            // of them, failed because H + mu I was not positive definite
  PetscInt rejected_steps = 0;        // trial points that did not lower the energy enough
  PetscReal final_shift = 0;          // mu at the end of the solve
  PetscBool shift_exhausted = PETSC_FALSE; // ended DIVERGED_LS_FAILURE: no mu <= 1e12 made H + mu I definite
};

// Statistics of the last TaoSolve; errors if the Tao is not of type "snewton".
PetscErrorCode TaoShiftedNewtonGetStats(Tao tao, ShiftedNewtonStats *stats);

} // namespace sf
