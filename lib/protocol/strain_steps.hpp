#pragma once
// The strain-step loop every scene shares (paper, Methods "Shear protocol"): for each strain of
// the protocol not yet in the run file — gamma = 0 first — name the step in the energy's error
// context, move the fixed layers, relax, record the step, print its progress line and rewrite
// the run file. The scene supplies what differs between scenes through StrainSteps.
#include <string>

#include "protocol/shear_run.hpp"

namespace sf {

class StrainSteps {
public:
  virtual ~StrainSteps() = default;
  virtual Energy &energy() = 0;
  virtual const FiberNetwork &network() const = 0; // whose fixed layers the shear moves
  // Relaxes step k at the current strain.
  virtual PetscErrorCode relax(std::size_t k, RelaxStats *stats) = 0;
  // Records the relaxed step k (of 0 .. last) in the run; returns its progress line.
  virtual std::string record(std::size_t k, std::size_t last, double gamma, const RelaxStats &stats) = 0;
  // Writes the run file after a step, or holds the write back (*written false; the scene's
  // first write may wait for a solve that read the options).
  virtual PetscErrorCode write(const RelaxStats &stats, bool *written) = 0;
};

// Runs the steps from run.steps.size() on; sets run.complete after the last one. With
// -abort_after_step k the process exits (status 137) once step k is written (resume tests).
PetscErrorCode run_strain_steps(const SceneSpec &spec, RunRecord &run, StrainSteps &scene, RealizationOutcome *outcome);

} // namespace sf
