// spherofiber-spheroid: overdamped dynamics of one standalone vertex-model spheroid (no fiber
// network) with cellular reconnections; writes the time series to HDF5 and prints progress.
#include <petscsys.h>

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/app_main.hpp"
#include "core/build_revision.hpp"
#include "core/options.hpp"
#include "core/rng.hpp"
#include "energy/evaluation_timing.hpp"
#include "observe/h5.hpp"
#include "scene/scene_spec.hpp"
#include "scene/spheroid_tissue.hpp"
#include "solve/overdamped_ts.hpp"
#include "tissue/reconnection_surface.hpp"
#include "tissue/tissue_dynamics.hpp"
#include "tissue/voronoi_tissue.hpp"

static const char help[] =
  "spherofiber-spheroid: overdamped relaxation of a standalone Voronoi spheroid, or of a periodic\n"
  "bulk tissue (-bulk_side L), in the vertex model\n"
  "(K_V = 10, K_A = 1, Gamma = 1, V0 = 1) with I->H / H->I reconnections (docs/reconnections.md).\n"
  "The tissue's options have spherofiber-run's names (-spheroid_*, -pretreat_*, -reconnect_*).\n"
  "Usage: spherofiber-spheroid -spheroid_radius 4.77 -spheroid_s0 5.0 -pretreat_time 600 -seed 1 -output run.h5\n"
  "Every option not used by the run is an error.\n\n";

namespace {

using sf::require;

struct Options {
  double bulk_side = 0; // > 0: a periodic bulk tissue of side L instead of a spheroid
  bool radius_set = false;
  double radius = 4.77;
  // Mechanics, time, step, sampling and reconnections, read as spherofiber-run reads them.
  sf::SpheroidSpec tissue;
  std::uint64_t seed = 1;
  bool progress = true;
  bool use_ts = false; // -spheroid_integrator_ts
  std::string output;
  Options() { tissue.record_interval = 1.0; } // this program's default; the composite's is 10
};

// The names this program's options had before they took spherofiber-run's.
PetscErrorCode refuse_old_names()
{
  PetscFunctionBeginUser;
  PetscCall(sf::refuse_renamed_options({{"-spheroid_time", "-pretreat_time"},
                                        {"-spheroid_dt", "-pretreat_dt"},
                                        {"-spheroid_record_interval", "-pretreat_record_interval"},
                                        {"-reconnect_interval", "-pretreat_reconnect_interval"}}));
  PetscFunctionReturn(0);
}

PetscErrorCode parse(Options *o)
{
  std::string seed = std::to_string(o->seed);
  PetscBool radius_set = PETSC_FALSE, progress = o->progress ? PETSC_TRUE : PETSC_FALSE, use_ts = o->use_ts ? PETSC_TRUE : PETSC_FALSE;
  PetscFunctionBeginUser;
  PetscOptionsBegin(PETSC_COMM_WORLD, nullptr, "standalone spheroid options", "spherofiber");
  PetscCall(PetscOptionsReal("-spheroid_radius", "Spheroid radius R (cells within R of the centre are kept)", "", o->radius, &o->radius, &radius_set));
  PetscCall(PetscOptionsReal("-bulk_side", "Instead of a spheroid, a bulk tissue periodic in x, y, z: a cube of side L with L^3 cells (L >= 5)", "", o->bulk_side, &o->bulk_side, nullptr));
  PetscCall(sf::parse_tissue_dynamics(PetscOptionsObject, &o->tissue));
  PetscCall(PetscOptionsBool("-spheroid_integrator_ts", "Integrate with a PETSc TS (-overdamped_ts_*, error control) instead of forward Euler", "", use_ts, &use_ts, nullptr));
  PetscCall(sf::get_string(PetscOptionsObject, "-seed", "Seed of the Voronoi tissue, an integer in [0, 2^64)", &seed));
  PetscCall(PetscOptionsBool("-progress", "Print one line per recorded sample", "", progress, &progress, nullptr));
  PetscCall(sf::get_string(PetscOptionsObject, "-output", "HDF5 output file", &o->output));
  PetscOptionsEnd();
  o->radius_set = radius_set;
  o->seed = sf::parse_seed(seed);
  o->progress = progress;
  o->use_ts = use_ts;
  PetscFunctionReturn(0);
}

void validate(const Options &o)
{
  require(o.bulk_side == 0 || o.bulk_side >= 5, "-bulk_side", o.bulk_side, "must be 0 (a spheroid) or at least 5");
  require(o.bulk_side == 0 || !o.radius_set, "-spheroid_radius", o.radius, "has no meaning for a bulk tissue (-bulk_side)");
  require(o.radius > 0 && o.radius <= 12, "-spheroid_radius", o.radius, "must lie in (0, 12] (the spheroid must fit the L = 32 box)");
  sf::validate_tissue_dynamics(o.tissue);
  require(o.tissue.pretreat_time > 0, "-pretreat_time", o.tissue.pretreat_time, "must be positive");
  require(!o.output.empty(), "-output", "\"\"", "must name a file");
  sf::h5::check_writable("-output", o.output);
}

void write_output(const Options &o, const std::vector<sf::TissueSample> &series, const sf::TissueDynamicsStats &stats,
                  const sf::Reconnector &reconnector, const sf::SurfaceMergeStats &merge, double evaluation_seconds,
                  const std::vector<double> &final_positions)
{
  const sf::CellMechanics &mech = o.tissue.mechanics;
  sf::h5::write_atomically(o.output, [&](sf::h5::File &file) {
    file.write("/final_positions", final_positions, {final_positions.size() / 3, 3}); // vertex-indexed
    file.group("/series");
    auto column = [&](const char *name, auto get) {
      std::vector<double> v;
      for (const auto &s : series) v.push_back(static_cast<double>(get(s)));
      file.write(std::string("/series/") + name, v);
    };
    column("time", [](const sf::TissueSample &s) { return s.time; });
    column("energy", [](const sf::TissueSample &s) { return s.energy; });
    column("mean_shape_index", [](const sf::TissueSample &s) { return s.mean_shape_index; });
    column("tension_energy", [](const sf::TissueSample &s) { return s.tension_energy; });
    column("i_to_h", [](const sf::TissueSample &s) { return s.i_to_h; });
    column("h_to_i", [](const sf::TissueSample &s) { return s.h_to_i; });
    column("rejected", [](const sf::TissueSample &s) { return s.rejected; });
    column("reversals", [](const sf::TissueSample &s) { return s.reversals; });
    column("dissolved", [](const sf::TissueSample &s) { return s.dissolved; });
    column("neighbour_changes", [](const sf::TissueSample &s) { return s.neighbour_changes; });
    column("polygons", [](const sf::TissueSample &s) { return s.polygons; });
    column("vertices", [](const sf::TissueSample &s) { return s.vertices; });
    const std::pair<const char *, double> real_attributes[] = {
      {"radius", o.bulk_side > 0 ? 0.0 : o.radius}, {"bulk_side", o.bulk_side}, {"s0", mech.s0}, {"k_v", mech.k_v}, {"k_a", mech.k_a}, {"gamma", mech.gamma}, {"dt", o.tissue.dt},
      {"reconnect_threshold", o.tissue.reconnection.threshold}, {"reconnect_new_length_factor", o.tissue.reconnection.new_length_factor},
      {"max_energy_increase", stats.max_energy_increase}, {"step_seconds", stats.step_seconds / std::max(1L, stats.steps)},
      {"evaluation_seconds", evaluation_seconds}, {"sweep_seconds", stats.sweep_seconds},
      {"validate_seconds", reconnector.validate_seconds()}, {"copy_seconds", reconnector.copy_seconds()}};
    for (const auto &[name, value] : real_attributes) file.attribute("/", name, value);
    const std::pair<const char *, long> int_attributes[] = {
      {"seed", static_cast<long>(o.seed)}, {"reconnect_interval", o.tissue.reconnect_interval}, {"cells", series.back().cells}, {"steps", stats.steps},
      {"sweeps", stats.sweeps}, {"ts_integrator", o.use_ts ? 1L : 0L}, {"rebuilds", stats.rebuilds}, {"merged_patches", merge.patches}, {"kept_two_edge_vertices", merge.kept_two_edge_vertices}};
    for (const auto &[name, value] : int_attributes) file.attribute("/", name, static_cast<std::int64_t>(value));
    std::string reasons;
    for (const auto &r : reconnector.rejections()) reasons += std::to_string(r.count) + " x " + r.reason + "\n";
    file.attribute("/", "rejections", reasons);
    file.attribute("/", "builds", std::string(sf::build_revision()));
  });
}

PetscErrorCode run()
{
  Options o;
  PetscFunctionBeginUser;
  PetscCall(refuse_old_names());
  PetscCall(parse(&o));
  PetscBool help_requested;
  PetscCall(PetscOptionsHasHelp(nullptr, &help_requested));
  if (help_requested) PetscFunctionReturn(0);
  validate(o);
  if (o.use_ts) { // reads (and checks) the -overdamped_ts_* options before the unused-option test
    TS ts;
    PetscCall(sf::create_overdamped_ts(&ts));
    PetscCall(TSSetFromOptions(ts));
    PetscCall(TSDestroy(&ts));
  }
  PetscCall(sf::check_unused_options());

  sf::TissueDynamicsSpec spec = sf::spheroid_dynamics(o.tissue, o.tissue.pretreat_time, o.tissue.record_interval);
  spec.overdamped.use_ts = o.use_ts;
  sf::Reconnector reconnector(spec.reconnection);

  sf::Box box;
  if (o.bulk_side > 0) {
    box.L = o.bulk_side;
    box.periodic_z = true;
  }
  sf::VoronoiTissue tissue = o.bulk_side > 0 ? sf::build_periodic_bulk_tissue(box, o.seed) : sf::build_voronoi_tissue(box, {{{0, 0, 0}, o.radius}}, o.seed);
  const sf::SurfaceMergeStats merge = sf::merge_exterior_patches(tissue.mesh, tissue.positions);
  double evaluation_seconds;
  PetscCall(sf::best_evaluation_seconds(*sf::make_tissue_energy(box, tissue.mesh, spec.mechanics, tissue.positions), 5, 20, &evaluation_seconds));
  PetscCall(PetscPrintf(PETSC_COMM_SELF, "[%s] %s = %g, s0 = %g, seed %llu: %d cells, %d polygons, %d vertices (%d surface patches merged); energy+gradient %.3f ms\n",
                        o.output.c_str(), o.bulk_side > 0 ? "periodic bulk, L" : "R", o.bulk_side > 0 ? o.bulk_side : o.radius, o.tissue.mechanics.s0, static_cast<unsigned long long>(o.seed), tissue.mesh.num_cells(),
                        tissue.mesh.num_polygons(), tissue.mesh.num_vertices, merge.patches, 1e3 * evaluation_seconds));
  auto print = [&](const sf::TissueSample &s) -> PetscErrorCode {
    PetscFunctionBeginUser;
    if (o.progress)
      PetscCall(PetscPrintf(PETSC_COMM_SELF, "t = %8.2f  E_VM = %.6f (tension %.4f)  s = %.5f  I->H %ld  H->I %ld  rejected %ld  reversals %ld  dissolved %ld  neighbour changes %ld\n",
                            s.time, s.energy, s.tension_energy, s.mean_shape_index, s.i_to_h, s.h_to_i, s.rejected, s.reversals, s.dissolved, s.neighbour_changes));
    PetscFunctionReturn(0);
  };
  std::vector<sf::TissueSample> series;
  sf::TissueDynamicsStats stats;
  PetscCall(sf::evolve_tissue(box, spec, tissue.mesh, tissue.positions, reconnector, print, &series, &stats));
  if (std::string error = tissue.mesh.validate(); !error.empty()) throw std::logic_error("final mesh invalid: " + error);
  write_output(o, series, stats, reconnector, merge, evaluation_seconds, tissue.positions);
  PetscCall(PetscPrintf(PETSC_COMM_SELF, "[%s] done: %ld steps (%.3f ms each), %ld sweeps (%.1f s in total, validation %.1f s), max energy rise in a step %g\n",
                        o.output.c_str(), stats.steps, 1e3 * stats.step_seconds / std::max(1L, stats.steps), stats.sweeps, stats.sweep_seconds,
                        reconnector.validate_seconds(), stats.max_energy_increase));
  for (const auto &r : reconnector.rejections()) PetscCall(PetscPrintf(PETSC_COMM_SELF, "  rejected %ld x %s\n", r.count, r.reason.c_str()));
  PetscFunctionReturn(0);
}

} // namespace

int main(int argc, char **argv) { return sf::run_petsc_program(argc, argv, "spherofiber-spheroid", help, run); }
