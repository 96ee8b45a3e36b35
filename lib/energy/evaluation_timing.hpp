#pragma once
// Timing of energy + gradient evaluations for benchmarks and run reports (never for tests).
#include <petscsys.h>

#include "energy/energy.hpp"

namespace sf {

// Seconds per energy + gradient at energy.positions(): the fastest of `batches` batches of
// `per_batch` evaluations each, the figure of an otherwise idle core.
PetscErrorCode best_evaluation_seconds(Energy &energy, int batches, int per_batch, double *seconds);

} // namespace sf
