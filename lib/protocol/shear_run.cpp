#include "protocol/shear_run.hpp"

#include <petsctao.h>

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "core/cpu_time.hpp"
#include "core/error.hpp"
#include "core/rng.hpp"
#include "core/text.hpp"
#include "interface/active_contraction.hpp"
#include "network/lammps_io.hpp"
#include "observe/h5.hpp"
#include "observe/run_file.hpp"
#include "protocol/resume_check.hpp"
#include "protocol/strain_steps.hpp"
#include "scene/fiber_scene.hpp"
#include "solve/relaxer.hpp"

namespace sf {

std::vector<double> shear_strains(const ShearSpec &shear)
{
  std::vector<double> g;
  const int n = static_cast<int>(std::floor(shear.gamma_max / shear.dgamma + 1e-9));
  for (int k = 0; k <= n; ++k) g.push_back(k * shear.dgamma);
  return g;
}

bool snapshot_wanted(const SceneSpec &spec, double gamma)
{
  for (double g : spec.snapshot_strains)
    if (std::abs(g - gamma) < 1e-9) return true;
  return false;
}

bool read_existing_output(const SceneSpec &spec, std::uint64_t seed, RealizationOutcome *outcome, RunRecord *run, bool *found)
{
  *found = spec.resume && std::filesystem::exists(outcome->path);
  if (!*found) return false;
  try {
    *run = read_run_file(outcome->path);
  } catch (const std::exception &e) {
    throw InputError("output file " + outcome->path + " cannot be resumed (" + e.what() +
                     "): it is damaged or not a run file; remove it, or pass another -output or -resume false");
  }
  // A file of another seed or of other options is neither resumed nor taken as this
  // realisation's result.
  if (run->seed != seed)
    throw InputError("output file " + outcome->path + " belongs to a different seed: remove it or pass -resume false");
  check_same_options(run->options, all_options(), outcome->path);
  // -shear_gamma_max may differ: a file holding at least the asked-for steps is this run's
  // result; a finished file with fewer is extended from its last state.
  const std::size_t wanted = shear_strains(spec.shear).size();
  run->complete = run->steps.size() >= wanted;
  outcome->skipped = run->complete;
  return outcome->skipped;
}

void check_realization_output(const SceneSpec &spec, int index)
{
  RealizationOutcome outcome;
  outcome.path = realization_output(spec, index);
  h5::check_writable("-output", outcome.path);
  RunRecord run;
  bool found;
  read_existing_output(spec, realisation_seed(spec.seed, static_cast<std::uint64_t>(index)), &outcome, &run, &found);
}

StepRow step_row(double gamma, const FiberObservables &fiber, const RelaxStats &stats)
{
  StepRow row;
  row.gamma = gamma;
  row.fiber = fiber;
  row.e_total = stats.energy;
  row.gnorm = stats.gnorm;
  row.seconds = stats.seconds;
  row.curvature_bound = stats.curvature_bound;
  row.iterations = stats.iterations;
  row.polish_iterations = stats.polish_iterations;
  row.evaluations = stats.evaluations;
  row.reason = stats.reason;
  return row;
}

static std::string certificate_text(const RelaxStats &stats) // for the progress line
{
  if (std::isnan(stats.curvature_bound)) return "";
  char text[48];
  std::snprintf(text, sizeof text, "  lambda_min > -%.0e", stats.curvature_bound);
  return text;
}

std::string all_options()
{
  char *text = nullptr;
  if (PetscOptionsGetAll(nullptr, &text)) return "";
  std::string s = text ? text : "";
  PetscFree(text);
  return s;
}

namespace {

// An unfinished file must belong to the same run: same seed and the same network.
void check_resumable(const RunRecord &run, const FiberScene &scene, const std::string &path)
{
  const std::size_t linkers = scene.linkers ? scene.linkers->size() : 0;
  if (run.configuration.size() != 3 * static_cast<std::size_t>(scene.num_nodes()) ||
      run.linker_rest.size() != linkers)
    throw std::runtime_error("output file " + path +
                             " belongs to a different run (network or linkers differ): remove it or pass -resume false");
}

// The gamma = 0 relaxation of an active scene shortens the linker rest lengths at every
// solver iteration (paper, Eq. active_linker_update); they stay fixed during shear.
Relaxer::IterationHook contraction_hook(FiberScene &scene, const ContractionRule &rule)
{
  return [&scene, rule, linkers = SpringRestLengths(*scene.linkers)](PetscInt, Relaxer::HookOutcome *out) mutable -> PetscErrorCode {
    out->changed = contract(rule, scene.network.box, scene.energy->positions().data(), linkers) > 0;
    out->done = contraction_finished(rule, linkers);
    return 0;
  };
}

// A fiber scene's part of the strain-step loop.
class ShearSteps final : public StrainSteps {
public:
  ShearSteps(const SceneSpec &spec, FiberScene &scene, Relaxer &relaxer, RunRecord &run, const std::string &path,
             std::function<PetscErrorCode()> before_first_write)
    : spec_(spec), scene_(scene), relaxer_(relaxer), run_(run), path_(path), before_first_write_(std::move(before_first_write))
  {
  }
  Energy &energy() override { return *scene_.energy; }
  const FiberNetwork &network() const override { return scene_.network; }

  PetscErrorCode relax(std::size_t k, RelaxStats *stats) override
  {
    PetscFunctionBeginUser;
    const bool contract = k == 0 && scene_.linkers && spec_.linkers.active;
    relaxer_.set_iteration_hook(contract ? contraction_hook(scene_, spec_.linkers.contraction) : nullptr);
    PetscCall(relaxer_.relax(stats));
    PetscFunctionReturn(0);
  }

  std::string record(std::size_t k, std::size_t last, double gamma, const RelaxStats &stats) override
  {
    const std::vector<double> &x = scene_.energy->positions();
    if (k == 0) run_.reference = x;
    if (scene_.linkers) run_.linker_rest = scene_.linkers->rest_lengths();
    StepRow row = step_row(gamma, measure_fiber(scene_, x, run_.reference, gamma), stats);
    row.attached = measure_attachments(scene_, x);
    row.contraction_updates = stats.hook_changes;
    run_.steps.push_back(row);
    run_.configuration = x;
    if (snapshot_wanted(spec_, gamma)) run_.snapshots.push_back({static_cast<std::int64_t>(k), gamma, run_.configuration});
    return formatted("[%s] step %3zu/%zu  gamma %.4f  E_FB %.10e  sigma %+.4e  its %7" PetscInt_FMT "  |g| %.2e  %-20s %.2fs%s", path_.c_str(),
                     k, last, gamma, row.fiber.e_fb, row.fiber.sigma, stats.iterations, stats.gnorm, stats.reason_name().c_str(), stats.seconds,
                     certificate_text(stats).c_str());
  }

  // Nothing is written before a solve that did real work has read the solver options (a start
  // that is already converged, such as the unstrained lattice, reads few), so a misspelled
  // option leaves no file behind.
  PetscErrorCode write(const RelaxStats &stats, bool *written) override
  {
    PetscFunctionBeginUser;
    *written = false;
    if (!options_checked_ && stats.iterations == 0 && !run_.complete) PetscFunctionReturn(0);
    if (!options_checked_) {
      if (before_first_write_) PetscCall(before_first_write_());
      if (!spec_.network.write_lammps.empty())
        write_lammps_data(scene_.network, {spec_.network.ks, spec_.network.kb}, spec_.network.write_lammps);
    }
    options_checked_ = true;
    write_run_file(path_, run_, scene_);
    *written = true;
    PetscFunctionReturn(0);
  }

private:
  const SceneSpec &spec_;
  FiberScene &scene_;
  Relaxer &relaxer_;
  RunRecord &run_;
  const std::string &path_;
  std::function<PetscErrorCode()> before_first_write_;
  bool options_checked_ = false;
};
} // namespace

PetscErrorCode run_shear_realization(const SceneSpec &spec, int index, const std::function<PetscErrorCode()> &before_first_write,
                                     RealizationOutcome *outcome)
{
  PetscFunctionBeginUser;
  const double cpu_at_start = process_cpu_seconds();
  outcome->path = realization_output(spec, index);
  const std::uint64_t seed = realisation_seed(spec.seed, static_cast<std::uint64_t>(index));
  RunRecord run;
  bool found;
  if (read_existing_output(spec, seed, outcome, &run, &found)) PetscFunctionReturn(0);

  FiberScene scene = build_fiber_scene(spec, seed);
  Energy &energy = *scene.energy;
  if (!run.steps.empty()) {
    check_resumable(run, scene, outcome->path);
    check_same_network(outcome->path, scene.network);
    energy.positions() = run.configuration;
    if (scene.linkers) scene.linkers->rest_lengths() = run.linker_rest;
    outcome->resumed_steps = static_cast<int>(run.steps.size());
  } else {
    run = RunRecord{};
  }
  run.scene_name = spec.name;
  run.options = all_options();
  take_up(run, cpu_at_start);
  run.seed = seed;
  run.realization = index;

  Relaxer relaxer(energy, spec.relax);
  PetscCall(relaxer.setup());
  TaoType type;
  PetscCall(TaoGetType(relaxer.tao(), &type));
  run.solver = type;
  // Rest lengths change inside the gamma = 0 solve: line-search and trust-region solvers fail
  // on an objective that changes under them (nls, bnls and lmvm fail their line search, ntr its
  // trust region, measured on this platform); FIRE, bqnls and bncg cope.
  const std::string solver = type;
  if (scene.linkers && spec.linkers.active && solver != "fire" && solver != "bqnls" && solver != "bncg")
    throw InputError("-linker_active contracts rest lengths at every iteration of the solve, which -tao_type " + solver +
                     " cannot follow: use -tao_type fire (the paper's protocol), bqnls or bncg");

  ShearSteps steps(spec, scene, relaxer, run, outcome->path, before_first_write);
  PetscCall(run_strain_steps(spec, run, steps, outcome));
  PetscFunctionReturn(0);
}

} // namespace sf
