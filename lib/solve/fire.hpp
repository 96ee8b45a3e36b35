#pragma once
// FIRE 2.0 minimiser (Guénolé et al., Comput. Mater. Sci. 175, 109584, 2020) as a TAO type:
// after RegisterFireTao(), select it with TaoSetType(tao, "fire") or -tao_type fire.
// Options are -tao_fire_*; see docs/design/fire.md.
#include <petsctao.h>

namespace sf {

// Registers TAO type "fire" (TaoRegister). Idempotent; call after PetscInitialize.
PetscErrorCode RegisterFireTao();

// Statistics of the last FIRE solve (for reports).
struct FireStats {
  PetscInt backoffs;                   // uphill moves (P <= 0): velocity zeroed, half step undone
  PetscInt node_restarts;              // -tao_fire_local_power: nodes restarted alone
  PetscInt displacement_limited_steps; // steps scaled down to -tao_fire_max_step
  PetscReal final_dt;                  // time step at the end of the solve
};

// Called from an update hook (TaoSetUpdate) that left the objective as it was: FIRE then skips
// its re-evaluation after the hook. No effect on other types.
PetscErrorCode TaoFireSetObjectiveUnchanged(Tao tao);

// The default of -tao_fire_local_power (call before TaoSetFromOptions). No effect on other types.
PetscErrorCode TaoFireSetLocalPower(Tao tao, PetscBool local_power);
// Whether the power test is per node; errors if the Tao is not of type "fire".
PetscErrorCode TaoFireGetLocalPower(Tao tao, PetscBool *local_power);

// Statistics of the last TaoSolve; errors if the Tao is not of type "fire".
PetscErrorCode TaoFireGetStats(Tao tao, FireStats *stats);

} // namespace sf
