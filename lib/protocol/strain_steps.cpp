#include "protocol/strain_steps.hpp"

#include <cstdlib>
#include <sstream>

#include "scene/fiber_scene.hpp"

namespace sf {

PetscErrorCode run_strain_steps(const SceneSpec &spec, RunRecord &run, StrainSteps &scene, RealizationOutcome *outcome)
{
  PetscFunctionBeginUser;
  const std::vector<double> strains = shear_strains(spec.shear);
  for (std::size_t k = run.steps.size(); k < strains.size(); ++k) {
    const double gamma = strains[k];
    std::ostringstream context;
    context << "shear step " << k << " (gamma = " << gamma << ") of " << outcome->path;
    scene.energy().set_context(context.str());
    apply_boundary_shear(scene.network(), gamma, scene.energy().positions());
    RelaxStats stats;
    PetscCall(scene.relax(k, &stats));
    const std::string line = scene.record(k, strains.size() - 1, gamma, stats);
    run.complete = k + 1 == strains.size();
    if (!stats.converged()) ++outcome->unconverged;
    bool written = false;
    PetscCall(scene.write(stats, &written));
    // Reported after the write, so a reported step is one a kill cannot lose.
    if (spec.progress) PetscCall(PetscPrintf(PETSC_COMM_SELF, "%s\n", line.c_str()));
    if (written && static_cast<int>(k) == spec.abort_after_step) std::_Exit(137);
  }
  PetscFunctionReturn(0);
}

} // namespace sf
