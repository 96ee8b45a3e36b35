#pragma once
// One HDF5 file per realisation: what was run (options, seed, network statistics), the
// per-step table, the network, the reference and latest relaxed configurations. It is
// rewritten after every step to a temporary file that is then renamed, so a killed run
// always leaves a consistent file to resume from.
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "observe/fiber_observables.hpp"

namespace sf {

namespace h5 {
class File;
}

struct StepRow {
  double gamma = 0;
  FiberObservables fiber;
  AttachmentObservables attached;      // written only for scenes with an inclusion
  std::int64_t contraction_updates = 0; // solver iterations that shortened linker rest lengths
  double e_total = 0;
  double gnorm = 0;
  double seconds = 0;
  double curvature_bound = std::numeric_limits<double>::quiet_NaN(); // lambda_min(H) > -bound; NaN: not certified
  std::int64_t iterations = 0;        // first solver
  std::int64_t polish_iterations = 0; // second solver (-relax_polish), else 0
  std::int64_t evaluations = 0;
  std::int64_t reason = 0; // TaoConvergedReason (> 0 converged)
};

// A relaxed configuration kept for visualisation (-snapshot_strains), in /snapshots/step_NNNN.
struct Snapshot {
  std::int64_t step = 0;
  double gamma = 0;
  std::vector<double> positions; // node-indexed, as /configuration/latest
};
std::string snapshot_group(std::int64_t step);

struct RunRecord {
  std::string scene_name, options, solver;
  // The builds that computed this file's states, oldest first and comma-separated: a resumed
  // run or one started from another's pretreatment adds its own when it differs from the last.
  // "unrecorded" stands for a file written before run files recorded it.
  std::string builds;
  // CPU seconds spent on this file: the earlier sessions' total (NaN for a file from before run
  // files recorded it) and this process's CPU clock when it took the file up.
  double cpu_seconds = 0, cpu_clock_at_start = 0;
  std::uint64_t seed = 0;
  std::int64_t realization = 0;
  std::vector<StepRow> steps;
  std::vector<double> reference;     // node-indexed relaxed gamma = 0 state
  std::vector<double> configuration; // node-indexed latest relaxed state
  std::vector<double> linker_rest;   // linker rest lengths of the latest state (toy control)
  std::vector<Snapshot> snapshots;
  bool complete = false;
};

// Writes path atomically (path.tmp, then rename); G(gamma) is recomputed from the steps.
// `extra` adds what a scene has beyond the fiber network (the composite's tissue, linkers and
// stage columns) to the same file before it is renamed.
void write_run_file(const std::string &path, const RunRecord &run, const FiberScene &scene,
                    const std::function<void(h5::File &)> &extra = {});
// Reads a file written by write_run_file (for resuming); throws std::runtime_error.
RunRecord read_run_file(const std::string &path);
// This process takes the run up (fresh, resumed or from another's pretreatment): adds its build
// revision to run.builds unless it is already the last one, and counts its CPU time from
// cpu_clock_at_start (process_cpu_seconds() where the realisation's work began) on.
void take_up(RunRecord &run, double cpu_clock_at_start);

} // namespace sf
