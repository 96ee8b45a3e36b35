#pragma once
// The paper's protocol for a composite scene (spheroids + network + dynamic linkers;
// docs/design/composite.md): overdamped pretreatment with reconnections, validity checks and
// re-pairing (rest lengths fixed); the gamma = 0 FIRE relaxation with per-iteration active
// contraction; quasi-static shear in dgamma steps, each relaxed with FIRE while contraction,
// validity checks and re-pairing go on and reconnections are attempted every
// -fire_reconnect_interval iterations as long as shortening is ongoing. The realisation file
// is rewritten after every pretreatment sample and every relaxed state (resumable).
#include <functional>

#include "protocol/shear_run.hpp"

namespace sf {

PetscErrorCode run_composite_realization(const SceneSpec &spec, int index, const std::function<PetscErrorCode()> &before_first_write,
                                         RealizationOutcome *outcome);

} // namespace sf
