#pragma once
// The TAO types this library adds: "fire" (FIRE 2.0) and "snewton" (shifted Newton).
#include <petscsys.h>

namespace sf {

// Registers every added TAO type (idempotent); call after PetscInitialize.
PetscErrorCode RegisterSolverTypes();

} // namespace sf
