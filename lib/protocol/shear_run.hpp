#pragma once
// Quasi-static yz shear of a fiber scene: relax at gamma = 0, then move the fixed layers by
// +-dgamma H/2 per increment and relax after each, recording observables and solver
// statistics, rewriting the realisation's HDF5 file after every step (resumable).
#include <cstdint>
#include <functional>
#include <string>

#include "observe/run_file.hpp"
#include "scene/scene_spec.hpp"
#include "solve/relaxer.hpp"

namespace sf {

struct RealizationOutcome {
  std::string path;
  bool skipped = false;    // the file was already complete
  int resumed_steps = 0;   // steps taken over from an unfinished file
  int unconverged = 0;     // steps whose solve stopped without converging
};

// Runs realisation `index` of the scene. `before_first_write` runs once, after the first
// solve and before any file is written (the caller checks the options database there).
PetscErrorCode run_shear_realization(const SceneSpec &spec, int index, const std::function<PetscErrorCode()> &before_first_write,
                                     RealizationOutcome *outcome);

// Strains of the protocol: 0, dgamma, ..., up to gamma_max (inclusive within 1e-9).
std::vector<double> shear_strains(const ShearSpec &shear);
// With -resume and an existing output file: reads it into *run and sets *found. Returns true
// (and marks the outcome skipped) when that file is already complete: nothing to do. A file
// of another seed is an error, finished or not.
bool read_existing_output(const SceneSpec &spec, std::uint64_t seed, RealizationOutcome *outcome, RunRecord *run, bool *found);
// Checks, before any work, what realisation `index` will write and resume: its output path
// (the folder exists and is writable, the path is not a folder) and, with -resume, an existing
// file (readable, same seed, same options). Throws InputError naming the problem.
void check_realization_output(const SceneSpec &spec, int index);
// The table row of a relaxed state: its strain, fiber observables and solver statistics.
StepRow step_row(double gamma, const FiberObservables &fiber, const RelaxStats &stats);
// Every option of the run as one text (recorded in the output file).
std::string all_options();
// Whether -snapshot_strains asks for the configuration at gamma.
bool snapshot_wanted(const SceneSpec &spec, double gamma);

} // namespace sf
