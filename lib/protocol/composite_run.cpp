#include "protocol/composite_run.hpp"

#include <petsctao.h>

#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/cpu_time.hpp"
#include "core/error.hpp"
#include "core/rng.hpp"
#include "core/text.hpp"
#include "interface/active_contraction.hpp"
#include "observe/composite_file.hpp"
#include "observe/h5.hpp"
#include "observe/linker_observables.hpp"
#include "observe/run_file.hpp"
#include "protocol/resume_check.hpp"
#include "protocol/strain_steps.hpp"
#include "scene/spheroid_scene.hpp"
#include "solve/overdamped.hpp"
#include "solve/relaxer.hpp"
#include "solve/step_schedule.hpp"
#include "tissue/cell_observables.hpp"

namespace sf {

namespace {

// Everything of one realisation that evolves: the scene, the reconnector and the records.
struct Composite {
  const SceneSpec &spec;
  SpheroidScene scene;
  Reconnector reconnector;
  RunRecord run;
  CompositeRecord record;
  std::string path;

  const Box &box() const { return scene.fibers.network.box; }

  // One reconnection sweep on the scene's mesh; rebuilds the energy when it changed and then
  // checks the linkers (validity, re-pairing). Returns whether the topology changed.
  bool reconnect_and_renew(RenewalCounts *renewal)
  {
    std::vector<double> vx = scene.vertex_positions();
    const bool changed = reconnector.sweep(box(), scene.mesh, vx) > 0;
    const int vanished = changed ? scene.replace_tissue(std::move(scene.mesh), vx) : 0;
    *renewal = scene.renewal->renew(scene.mesh_positions(), *scene.linkers);
    renewal->vanished = vanished;
    return changed;
  }

  // One active update of every linker's rest length (paused ones keep theirs); returns
  // whether any was shortened.
  bool contract_once() { return contract(spec.linkers.contraction, box(), scene.energy().positions().data(), *scene.linkers) > 0; }

  bool shortening_ongoing() const { return spec.linkers.active && !contraction_finished(spec.linkers.contraction, *scene.linkers); }

  // The linkers as saved: fiber node, polygon identity, rest length.
  void save_state()
  {
    run.configuration = scene.energy().positions();
    record.mesh = scene.mesh;
    record.linkers.clear();
    for (const PolygonLinker &l : scene.linkers->linkers())
      record.linkers.push_back({l.fiber_node, l.polygon_id, l.rest_length});
    record.reconnections = reconnector.counts();
  }

  void write()
  {
    save_state();
    write_run_file(path, run, scene.fibers, [this](h5::File &f) { write_composite(f, record); });
  }

  void keep_pretreated_state()
  {
    save_state();
    record.pretreated = PretreatedState{run.configuration, record.mesh, record.linkers, record.reconnections};
  }

  // Starts from another run's pretreated state (same realisation, same pretreatment).
  void start_from_pretreated(const std::string &source, std::uint64_t seed)
  {
    const RunRecord other = read_run_file(source);
    const CompositeRecord from = read_composite(h5::File::open_read(source));
    const SpheroidSpec &sph = spec.spheroids;
    if (other.seed != seed || !from.pretreated || from.pretreat_steps != std::lround(sph.pretreat_time / sph.dt))
      throw InputError("-pretreated_from " + source + ": not the finished pretreatment of this realisation (seed " + std::to_string(seed) +
                       ", " + std::to_string(std::lround(sph.pretreat_time / sph.dt)) + " steps)");
    const PretreatedState &p = *from.pretreated;
    run.builds = other.builds; // the pretreatment's own, then this run's
    run.configuration = p.positions;
    record.mesh = p.mesh;
    record.linkers = p.linkers;
    record.reconnections = p.reconnections;
    record.pretreatment = from.pretreatment;
    record.pretreat_steps = from.pretreat_steps;
    record.pretreat_step_seconds = from.pretreat_step_seconds;
    record.pretreat_sweep_seconds = from.pretreat_sweep_seconds;
    record.pretreated = p;
    restore();
  }

  // Puts a saved state back: positions, topology, linkers and counters.
  void restore()
  {
    const int nf = scene.vertex_offset();
    if (3 * static_cast<std::size_t>(nf + record.mesh.num_vertices) != run.configuration.size())
      throw std::runtime_error("output file " + path + " belongs to a different run (network or tissue differ): remove it or pass -resume false");
    std::copy_n(run.configuration.begin(), 3 * nf, scene.energy().positions().begin());
    // The saved linkers by polygon id; replace_tissue points them at their polygons.
    auto &linkers = scene.linkers->linkers();
    linkers.clear();
    for (const SavedLinker &s : record.linkers) linkers.push_back({static_cast<int>(s.fiber_node), -1, {}, s.rest_length, s.polygon_id});
    if (scene.replace_tissue(record.mesh, std::vector<double>(run.configuration.begin() + 3 * nf, run.configuration.end())) > 0)
      throw std::runtime_error("output file " + path + ": a saved linker refers to a polygon the saved tissue lacks");
    reconnector.restore_counts(record.reconnections);
  }
};

PetscErrorCode pretreat(Composite &c, const std::function<PetscErrorCode()> &check_options, bool *checked)
{
  const SpheroidSpec &sph = c.spec.spheroids;
  const long total = std::lround(sph.pretreat_time / sph.dt), record = std::lround(sph.record_interval / sph.dt);
  const OverdampedSpec od{sph.dt, 1.0};
  auto sample = [&c, &sph](long step) {
    const ReconnectionCounts &n = c.reconnector.counts();
    const LinkerObservables lo = measure_linkers(*c.scene.linkers, c.box(), c.scene.energy().positions().data());
    PretreatSample s{step * sph.dt, c.scene.vertex_model_energy(), c.scene.energy().group_energy(TermGroup::Fiber), lo.energy, lo.count,
                     0, n.i_to_h, n.h_to_i, c.scene.mesh.num_cells(), c.scene.mesh.num_vertices};
    return s;
  };
  PetscLogDouble start, now;
  PetscFunctionBeginUser;
  PetscCall(PetscTime(&start));
  if (c.record.pretreatment.empty()) c.record.pretreatment.push_back(sample(0));
  long new_assignments = c.record.pretreatment.back().new_assignments;
  auto advance = [&](long step, long chunk) -> PetscErrorCode {
    PetscFunctionBeginUser;
    std::ostringstream context;
    context << "pretreatment step " << step << " (t = " << step * sph.dt << ") of " << c.path;
    c.scene.energy().set_context(context.str());
    OverdampedStats stats;
    PetscCall(advance_overdamped(c.scene.energy(), od, chunk, &stats));
    c.record.pretreat_step_seconds += stats.seconds;
    PetscFunctionReturn(0);
  };
  auto sweep = [&](long) -> PetscErrorCode {
    PetscLogDouble t0, t1;
    PetscFunctionBeginUser;
    PetscCall(PetscTime(&t0));
    RenewalCounts renewal;
    c.reconnect_and_renew(&renewal);
    new_assignments += renewal.added;
    PetscCall(PetscTime(&t1));
    c.record.pretreat_sweep_seconds += t1 - t0;
    PetscFunctionReturn(0);
  };
  auto record_sample = [&](long step) -> PetscErrorCode {
    PetscFunctionBeginUser;
    PretreatSample s = sample(step);
    s.new_assignments = new_assignments;
    c.record.pretreatment.push_back(s);
    c.record.pretreat_steps = step;
    if (step == total) c.keep_pretreated_state();
    PetscCall(PetscTime(&now));
    if (c.spec.progress)
      PetscCall(PetscPrintf(PETSC_COMM_SELF, "[%s] pretreatment t %7.2f/%g  E_VM %.6e  E_FB %.6e  linkers %3" PetscInt64_FMT "/%d  new %" PetscInt64_FMT "  I->H %" PetscInt64_FMT "  H->I %" PetscInt64_FMT "  %.1fs (%.2f ms/step)\n",
                            c.path.c_str(), s.time, sph.pretreat_time, s.e_vm, s.e_fb, s.linkers, c.scene.renewal->target(), s.new_assignments, s.i_to_h, s.h_to_i, now - start,
                            1e3 * (c.record.pretreat_step_seconds + c.record.pretreat_sweep_seconds) / step));
    if (!*checked) PetscCall(check_options());
    *checked = true;
    c.write();
    PetscFunctionReturn(0);
  };
  PetscCall(run_step_schedule({total, sph.reconnect_interval, record}, c.record.pretreat_steps, advance, sweep, record_sample));
  // No pretreatment at all, or a file from before /pretreated was kept: the state before the
  // first relaxation is the pretreated one (never a later state).
  if (!c.record.pretreated && c.run.steps.empty()) c.keep_pretreated_state();
  PetscFunctionReturn(0);
}

// What happens inside one FIRE relaxation besides the solver's own steps.
struct StageCounters {
  long new_assignments = 0, vanished = 0, invalid = 0, restarts = 0, contraction_updates = 0; // vanished: polygon gone in a reconnection
  std::array<long, kPolygonDefects> invalid_by_defect{};
  void count(const RenewalCounts &r)
  {
    new_assignments += r.added;
    vanished += r.vanished;
    invalid += r.invalid;
    for (int d = 0; d < kPolygonDefects; ++d) invalid_by_defect[d] += r.invalid_by_defect[d];
  }
  std::string invalid_reasons() const // e.g. "edge below the minimum 12, area below the minimum 3"
  {
    std::string text;
    for (int d = 1; d < kPolygonDefects; ++d)
      if (invalid_by_defect[d]) text += (text.empty() ? "" : ", ") + std::string(polygon_defect_name(static_cast<PolygonDefect>(d))) + " " + std::to_string(invalid_by_defect[d]);
    return text.empty() ? "none" : text;
  }
};

void accumulate(const RelaxStats &stats, RelaxStats *total)
{
  total->iterations += stats.iterations;
  total->polish_iterations += stats.polish_iterations;
  total->evaluations += stats.evaluations;
  total->seconds += stats.seconds;
  total->energy = stats.energy;
  total->gnorm = stats.gnorm;
  total->reason = stats.reason;
}

// FIRE (the paper's protocol): contraction at every iteration, renewal every
// renewal_interval iterations and, while shortening goes on, a reconnection sweep every
// fire_reconnect_interval iterations, which restarts the solve when it changes the topology.
PetscErrorCode relax_stage_fire(Composite &c, StageCounters *counters, RelaxStats *total)
{
  const SpheroidSpec &sph = c.spec.spheroids;
  VertexMesh pending_mesh;
  std::vector<double> pending_x;
  bool capped = false;
  // Iterations of the earlier solves of this stage (a reconnection restarts the solve) and the
  // last energy check: cadences and the energy criterion run on the stage's count.
  Relaxer::StageClock clock;
  auto hook = [&](PetscInt its, Relaxer::HookOutcome *out) -> PetscErrorCode {
    PetscFunctionBeginUser;
    const long iteration = clock.iterations + its;
    if (iteration >= sph.stage_max_iterations) { // restarts reset TAO's own cap: this one holds
      capped = out->interrupt = true;
      PetscFunctionReturn(0);
    }
    if (its > 0 && iteration % sph.progress_interval == 0 && c.spec.progress)
      PetscCall(PetscPrintf(PETSC_COMM_SELF, "[%s]   ... %ld iterations  E_FB %.8e  linkers %zu (new %ld, removed %ld vanished + %ld invalid: %s)  restarts %ld  contraction updates %ld\n",
                            c.path.c_str(), iteration, c.scene.energy().group_energy(TermGroup::Fiber), c.scene.linkers->linkers().size(),
                            counters->new_assignments, counters->vanished, counters->invalid, counters->invalid_reasons().c_str(), counters->restarts,
                            counters->contraction_updates));
    // Reconnections are tried on a copy: a change ends this solve, the protocol rebuilds.
    if (its > 0 && iteration % sph.fire_reconnect_interval == 0 && c.shortening_ongoing()) {
      pending_mesh = c.scene.mesh;
      pending_x = c.scene.vertex_positions();
      if (c.reconnector.sweep(c.box(), pending_mesh, pending_x) > 0) {
        out->interrupt = true;
        PetscFunctionReturn(0);
      }
    }
    if (c.spec.linkers.active && c.contract_once()) {
      out->changed = true;
      ++counters->contraction_updates;
    }
    if (sph.renewal && its > 0 && iteration % sph.renewal_interval == 0) {
      const RenewalCounts r = c.scene.renewal->renew(c.scene.mesh_positions(), *c.scene.linkers);
      counters->count(r);
      out->changed = out->changed || r.changed();
    }
    PetscFunctionReturn(0);
  };

  PetscFunctionBeginUser;
  *total = {};
  for (;;) {
    Relaxer relaxer(c.scene.energy(), c.spec.relax);
    PetscCall(relaxer.setup());
    relaxer.set_iteration_hook(hook);
    relaxer.continue_stage(clock);
    RelaxStats stats;
    PetscCall(relaxer.relax(&stats));
    clock = relaxer.stage_clock();
    accumulate(stats, total);
    if (capped) {
      total->reason = TAO_DIVERGED_MAXITS;
      break;
    }
    if (!stats.interrupted) break;
    // The sweep of the interrupted iteration: apply it, then check the linkers.
    ++counters->restarts;
    const int vanished = c.scene.replace_tissue(std::move(pending_mesh), pending_x);
    RenewalCounts r = c.scene.renewal->renew(c.scene.mesh_positions(), *c.scene.linkers);
    r.vanished = vanished;
    counters->count(r);
  }
  PetscFunctionReturn(0);
}

// Any other TAO solver (docs/design/composite.md): solve with the objective fixed; then apply
// updates_per_solve contraction updates, the linker check and, while shortening goes on, a
// reconnection sweep; solve again until a round changes nothing.
PetscErrorCode relax_stage_between_solves(Composite &c, StageCounters *counters, RelaxStats *total)
{
  const SpheroidSpec &sph = c.spec.spheroids;
  PetscFunctionBeginUser;
  *total = {};
  for (;;) {
    Relaxer relaxer(c.scene.energy(), c.spec.relax); // a new Hessian pattern for the current linkers
    PetscCall(relaxer.setup());
    RelaxStats stats;
    PetscCall(relaxer.relax(&stats));
    accumulate(stats, total);
    if (c.spec.progress)
      PetscCall(PetscPrintf(PETSC_COMM_SELF, "[%s]   ... solve: %" PetscInt_FMT " iterations  |g| %.2e  %s  E_FB %.8e  linkers %zu  contraction updates %ld  %.1fs\n",
                            c.path.c_str(), stats.iterations, stats.gnorm, stats.reason_name().c_str(), c.scene.energy().group_energy(TermGroup::Fiber),
                            c.scene.linkers->linkers().size(), counters->contraction_updates, stats.seconds));
    if (!stats.converged()) break;
    bool changed = false;
    for (int u = 0; c.spec.linkers.active && u < sph.updates_per_solve && c.contract_once(); ++u) {
      changed = true;
      ++counters->contraction_updates;
    }
    RenewalCounts r;
    if (!c.shortening_ongoing()) {
      if (sph.renewal) r = c.scene.renewal->renew(c.scene.mesh_positions(), *c.scene.linkers);
    } else if (c.reconnect_and_renew(&r)) {
      changed = true;
      ++counters->restarts;
    }
    counters->count(r);
    if (!changed && !r.changed()) break;
  }
  PetscFunctionReturn(0);
}

CellsAtZero cells_at_zero(const MeshPositions &m, const CellMechanics &mech)
{
  const CellTable table = measure_cells(m, mech);
  CellsAtZero cells{{table.layer.begin(), table.layer.end()}, table.volume, table.shape_index, table.pressure, table.tau_max, table.anisotropy};
  return cells;
}

// A composite's part of the strain-step loop: the relaxation with contraction, renewal and
// reconnections, and the linker and tissue rows beside the fiber ones.
class CompositeSteps final : public StrainSteps {
public:
  CompositeSteps(Composite &c, bool per_iteration, std::function<PetscErrorCode()> check_options)
    : c_(c), per_iteration_(per_iteration), check_options_(std::move(check_options))
  {
  }
  Energy &energy() override { return c_.scene.energy(); }
  const FiberNetwork &network() const override { return c_.scene.fibers.network; }

  PetscErrorCode relax(std::size_t, RelaxStats *stats) override
  {
    PetscFunctionBeginUser;
    counters_ = StageCounters{};
    reconnections_before_ = c_.reconnector.counts().i_to_h + c_.reconnector.counts().h_to_i;
    if (per_iteration_) PetscCall(relax_stage_fire(c_, &counters_, stats));
    else PetscCall(relax_stage_between_solves(c_, &counters_, stats));
    PetscFunctionReturn(0);
  }

  std::string record(std::size_t k, std::size_t last, double gamma, const RelaxStats &stats) override
  {
    const SceneSpec &spec = c_.spec;
    const std::vector<double> &x = c_.scene.energy().positions();
    if (k == 0) {
      c_.run.reference.assign(x.begin(), x.begin() + 3 * c_.scene.vertex_offset()); // U_NA and displacements: fiber nodes
      c_.record.linkers_at_zero = static_cast<std::int64_t>(c_.scene.linkers->linkers().size());
      c_.record.cells_at_zero = cells_at_zero(c_.scene.mesh_positions(), c_.scene.mechanics);
    }
    const StepRow row = step_row(gamma, measure_fiber(c_.scene.fibers, x, c_.run.reference, gamma), stats);
    c_.run.steps.push_back(row);

    const LinkerObservables lo = measure_linkers(*c_.scene.linkers, c_.box(), x.data());
    CompositeRow cr;
    cr.e_vm = c_.scene.vertex_model_energy();
    cr.e_linker = lo.energy;
    cr.linker_force = lo.force;
    cr.linker_length_mean = lo.length_mean;
    cr.linker_rest_mean = lo.rest_mean;
    cr.linkers = lo.count;
    cr.target = c_.scene.renewal->target();
    cr.new_assignments = counters_.new_assignments;
    cr.vanished = counters_.vanished;
    cr.invalid = counters_.invalid;
    cr.intervals = std::max<std::int64_t>(1, (stats.iterations + spec.relax.check_interval - 1) / spec.relax.check_interval);
    cr.activity = static_cast<double>(cr.new_assignments) / cr.intervals;
    cr.cumulative_new = (k == 0 ? 0 : c_.record.rows.back().cumulative_new + cr.new_assignments);
    cr.chi = c_.record.linkers_at_zero > 0 ? static_cast<double>(cr.cumulative_new) / c_.record.linkers_at_zero : 0.0;
    cr.reconnections = c_.reconnector.counts().i_to_h + c_.reconnector.counts().h_to_i - reconnections_before_;
    cr.restarts = counters_.restarts;
    cr.contraction_updates = counters_.contraction_updates;
    c_.record.rows.push_back(cr);
    if (snapshot_wanted(spec, gamma)) {
      c_.run.snapshots.push_back({static_cast<std::int64_t>(k), gamma, x});
      TissueSnapshot snap{static_cast<std::int64_t>(k), c_.scene.mesh, {}, {}};
      for (const PolygonLinker &l : c_.scene.linkers->linkers()) {
        snap.linker_nodes.push_back(l.fiber_node);
        snap.linker_polygons.push_back(l.polygon);
      }
      c_.record.snapshots.push_back(std::move(snap));
    }
    return formatted("[%s] step %3zu/%zu  gamma %.4f  E_FB %.8e  sigma %+.4e  E_VM %.5e  F_L %.3e  linkers %3" PetscInt64_FMT "/%" PetscInt64_FMT
                     "  new %3" PetscInt64_FMT "  its %7" PetscInt_FMT "  restarts %" PetscInt64_FMT "  %-18s %.1fs",
                     c_.path.c_str(), k, last, gamma, row.fiber.e_fb, row.fiber.sigma, cr.e_vm, cr.linker_force, cr.linkers, cr.target,
                     cr.new_assignments, stats.iterations, cr.restarts, stats.reason_name().c_str(), stats.seconds);
  }

  PetscErrorCode write(const RelaxStats &, bool *written) override
  {
    PetscFunctionBeginUser;
    PetscCall(check_options_());
    c_.write();
    *written = true;
    PetscFunctionReturn(0);
  }

private:
  Composite &c_;
  bool per_iteration_;
  std::function<PetscErrorCode()> check_options_;
  StageCounters counters_;
  long reconnections_before_ = 0;
};

} // namespace

PetscErrorCode run_composite_realization(const SceneSpec &spec, int index, const std::function<PetscErrorCode()> &before_first_write,
                                         RealizationOutcome *outcome)
{
  PetscFunctionBeginUser;
  const double cpu_at_start = process_cpu_seconds();
  outcome->path = realization_output(spec, index);
  const std::uint64_t seed = realisation_seed(spec.seed, static_cast<std::uint64_t>(index));
  RunRecord existing;
  bool resuming;
  if (read_existing_output(spec, seed, outcome, &existing, &resuming)) PetscFunctionReturn(0); // before the long set-up
  std::string pretreated_source;
  if (!spec.spheroids.pretreated_from.empty()) {
    SceneSpec source = spec;
    source.output = spec.spheroids.pretreated_from;
    pretreated_source = realization_output(source, index);
    h5::File::open_read(pretreated_source); // unreadable: stop before the (long) set-up
  }
  PetscLogDouble setup_start, setup_end;
  PetscCall(PetscTime(&setup_start));
  const bool tissue_from_file = resuming || !pretreated_source.empty();
  Composite c{spec, build_spheroid_scene(spec, seed, tissue_from_file), Reconnector(spec.spheroids.reconnection), std::move(existing), {}, outcome->path};
  PetscCall(PetscTime(&setup_end));
  bool checked = false;
  auto check_options = [&]() -> PetscErrorCode {
    PetscFunctionBeginUser;
    if (!checked && before_first_write) PetscCall(before_first_write());
    checked = true;
    PetscFunctionReturn(0);
  };
  if (resuming) {
    check_same_network(outcome->path, c.scene.fibers.network);
    c.record = read_composite(h5::File::open_read(outcome->path));
    c.restore();
    outcome->resumed_steps = static_cast<int>(c.run.steps.size());
  } else {
    c.record.prerelax_seconds = setup_end - setup_start;
    if (!pretreated_source.empty()) c.start_from_pretreated(pretreated_source, seed);
  }
  c.run.scene_name = spec.name;
  c.run.options = all_options();
  take_up(c.run, cpu_at_start);
  c.run.seed = seed;
  c.run.realization = index;
  {
    Relaxer probe(c.scene.energy(), spec.relax); // reads the solver options before any output
    PetscCall(probe.setup());
    TaoType type;
    PetscCall(TaoGetType(probe.tao(), &type));
    c.run.solver = type;
  }
  const bool per_iteration = c.run.solver == "fire";

  PetscCall(pretreat(c, check_options, &checked));
  CompositeSteps steps(c, per_iteration, check_options);
  PetscCall(run_strain_steps(spec, c.run, steps, outcome));
  PetscFunctionReturn(0);
}

} // namespace sf
