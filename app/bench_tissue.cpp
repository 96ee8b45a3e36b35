// Benchmark of the vertex-model hot paths on standalone Voronoi spheroids (prints figures;
// never a test): energy + gradient of the three terms, and an overdamped forward-Euler step
// with its reconnection sweeps, for R = 4.77 and R = 6; then the overdamped step of the
// composite scenes 1 x R4.77 and 8 x R3 (energy + gradient, FIRE iteration); then the mesh upkeep
// of one reconnection in a bulk tissue. Options: -help.
#include <petscsys.h>

#include <algorithm>
#include <memory>
#include <vector>

#include "bench_shared.hpp"
#include "core/rng.hpp"
#include "solve/solver_types.hpp"
#include "energy/evaluation_timing.hpp"
#include "scene/spheroid_scene.hpp"
#include "solve/overdamped.hpp"
#include "tissue/reconnection_surface.hpp"
#include "tissue/tissue_dynamics.hpp"
#include "tissue/voronoi_tissue.hpp"

namespace {

struct EvaluationTimes {
  double terms = 0, energy = 0; // s per energy + gradient: the three terms alone, through sf::Energy
};

// Best of 10 batches: the figure of an idle core, robust to other processes' bursts.
PetscErrorCode time_evaluations(const sf::Box &box, const sf::VertexMesh &mesh, const std::vector<double> &positions,
                                PetscInt evaluations, EvaluationTimes *out)
{
  PetscFunctionBeginUser;
  const std::unique_ptr<sf::Energy> energy = sf::make_tissue_energy(box, mesh, sf::CellMechanics{}, positions);
  std::vector<double> g(positions.size());
  out->terms = 1e300;
  for (int batch = 0; batch < 10; ++batch) {
    const double t0 = now();
    for (PetscInt i = 0; i < evaluations; ++i)
      for (const auto &term : energy->terms()) term->energy_gradient(box, positions.data(), g.data());
    out->terms = std::min(out->terms, (now() - t0) / evaluations);
  }
  PetscCall(sf::best_evaluation_seconds(*energy, 10, static_cast<int>(evaluations), &out->energy));
  PetscFunctionReturn(0);
}

// A standalone spheroid (s0 = 5): energy + gradient of the Voronoi cut and of the surface-merged
// spheroid that the dynamics evolves; then the overdamped step of that dynamics with its
// reconnection sweeps (every 10 steps) amortised, timed over t = 20..20 + time after 20 t0 of
// the initial relaxation (which has most of the reconnections).
PetscErrorCode time_spheroid(double radius, PetscInt evaluations, double time, std::uint64_t seed)
{
  PetscFunctionBeginUser;
  const sf::Box box;
  sf::VoronoiTissue t = sf::build_voronoi_tissue(box, {{{0, 0, 0}, radius}}, seed);
  EvaluationTimes cut, merged;
  PetscCall(time_evaluations(box, t.mesh, t.positions, evaluations, &cut));
  const int cut_polygons = t.mesh.num_polygons(), cut_vertices = t.mesh.num_vertices;
  sf::merge_exterior_patches(t.mesh, t.positions);
  PetscCall(time_evaluations(box, t.mesh, t.positions, evaluations, &merged));
  const int merged_polygons = t.mesh.num_polygons(), merged_vertices = t.mesh.num_vertices;
  sf::TissueDynamicsSpec spec;
  sf::Reconnector reconnector(spec.reconnection);
  std::vector<sf::TissueSample> series;
  sf::TissueDynamicsStats warm, timed;
  spec.total_time = spec.record_interval = 20;
  PetscCall(sf::evolve_tissue(box, spec, t.mesh, t.positions, reconnector, nullptr, &series, &warm));
  spec.total_time = spec.record_interval = time;
  const long before = reconnector.counts().i_to_h + reconnector.counts().h_to_i;
  PetscCall(sf::evolve_tissue(box, spec, t.mesh, t.positions, reconnector, nullptr, &series, &timed));
  const long changes = reconnector.counts().i_to_h + reconnector.counts().h_to_i - before;
  PetscCall(PetscPrintf(PETSC_COMM_SELF,
                        "R = %.2f: %d cells\n"
                        "  Voronoi cut (%d polygons, %d vertices): energy+gradient %8.4f ms (three terms), %8.4f ms (sf::Energy)\n"
                        "  surface merged (%d polygons, %d vertices): energy+gradient %8.4f ms (three terms), %8.4f ms (sf::Energy)\n"
                        "  overdamped step with sweeps, t = 20..%g: %8.4f ms (stepping %.4f + sweeps %.4f; %ld steps, %ld reconnections)\n",
                        radius, t.mesh.num_cells(), cut_polygons, cut_vertices, 1e3 * cut.terms, 1e3 * cut.energy, merged_polygons,
                        merged_vertices, 1e3 * merged.terms, 1e3 * merged.energy, 20 + time,
                        1e3 * (timed.step_seconds + timed.sweep_seconds) / timed.steps, 1e3 * timed.step_seconds / timed.steps,
                        1e3 * timed.sweep_seconds / timed.steps, timed.steps, changes));
  PetscFunctionReturn(0);
}

// The composite scene of the paper (1 x R4.77 or 8 x R3 in the 32^3 network, linkers assigned):
// energy + gradient of E_VM + E_FB + E_LS through sf::Energy, one FIRE iteration (fixed count,
// no stopping test) and one overdamped step, without reconnection sweeps.
PetscErrorCode time_composite(int count, double radius, PetscInt steps, PetscInt evaluations, std::uint64_t seed)
{
  PetscFunctionBeginUser;
  sf::SceneSpec spec;
  spec.cavities = {count, radius};
  spec.spheroids.enabled = true;
  spec.spheroids.prerelax_time = 0;
  sf::SpheroidScene scene = sf::build_spheroid_scene(spec, seed);
  double evaluation;
  PetscCall(sf::best_evaluation_seconds(scene.energy(), 10, static_cast<int>(evaluations), &evaluation));
  sf::RelaxStats fire;
  PetscCall(time_fire(scene.energy(), steps, &fire));
  sf::OverdampedStats stats;
  PetscCall(sf::advance_overdamped(scene.energy(), {0.005, 1.0}, steps, &stats));
  PetscCall(PetscPrintf(PETSC_COMM_SELF,
                        "composite %d x R%.2f: %d vertices + %d fiber nodes, %zu linkers\n"
                        "  energy+gradient %8.4f ms, FIRE iteration %8.4f ms (%" PetscInt_FMT "), overdamped step %8.4f ms (%" PetscInt_FMT " steps)\n",
                        count, radius, scene.mesh.num_vertices, scene.vertex_offset(), scene.linkers->linkers().size(), 1e3 * evaluation,
                        1e3 * fire.seconds / fire.iterations, fire.iterations, 1e3 * stats.seconds / steps, steps));
  PetscFunctionReturn(0);
}

// The mesh upkeep of one reconnection on the bulk tissue that spheroids are cut from (side 14,
// as for R = 4.77): rebuilding the derived arrays (whole, or refreshed around one vertex as a
// reconnection does), the local check and the rollback copy, each the best of 10 batches.
PetscErrorCode time_mesh_upkeep(std::uint64_t seed)
{
  PetscFunctionBeginUser;
  sf::Box box;
  box.L = 14;
  box.periodic_z = true;
  sf::VoronoiTissue t = sf::build_periodic_bulk_tissue(box, seed);
  auto best_ms = [](auto &&work) {
    double best = 1e300;
    for (int batch = 0; batch < 10; ++batch) {
      const double t0 = now();
      for (int i = 0; i < 20; ++i) work();
      best = std::min(best, (now() - t0) / 20);
    }
    return 1e3 * best;
  };
  volatile std::size_t sink = 0; // keeps the work from being optimised away
  const double rebuild = best_ms([&] { t.mesh.build_incidence(); });
  // What a reconnection does instead: the vertices of the polygons through one vertex touched.
  std::vector<int> touched;
  for (int p = 0; p < t.mesh.num_polygons(); ++p)
    if (std::find(t.mesh.polygon_loop(p), t.mesh.polygon_loop(p) + t.mesh.polygon_size(p), 0) != t.mesh.polygon_loop(p) + t.mesh.polygon_size(p))
      touched.insert(touched.end(), t.mesh.polygon_loop(p), t.mesh.polygon_loop(p) + t.mesh.polygon_size(p));
  // A baseline tree of jobs/bench-kernels may predate the refresh: its row is then left out.
  const double refresh = [&](auto &mesh) {
    if constexpr (requires { mesh.refresh_incidence(touched); }) return best_ms([&] { mesh.refresh_incidence(touched); });
    else return -1.0;
  }(t.mesh);
  const double check = best_ms([&] { sink = sink + t.mesh.validate_near({0, 1, 2}).size(); });
  const double copy = best_ms([&] { sink = sink + sf::VertexMesh(t.mesh).edges.size(); });
  PetscCall(PetscPrintf(PETSC_COMM_SELF, "bulk tissue side 14: %d cells, %d polygons\n", t.mesh.num_cells(), t.mesh.num_polygons()));
  PetscCall(PetscPrintf(PETSC_COMM_SELF, "  build_incidence %8.4f ms, validate_near %8.4f ms, mesh copy %8.4f ms", rebuild, check, copy));
  if (refresh >= 0) PetscCall(PetscPrintf(PETSC_COMM_SELF, ", refresh_incidence %8.4f ms (%zu vertices touched)", refresh, touched.size()));
  PetscCall(PetscPrintf(PETSC_COMM_SELF, "\n"));
  PetscFunctionReturn(0);
}

} // namespace

int main(int argc, char **argv)
{
  PetscCall(PetscInitialize(&argc, &argv, nullptr, "spherofiber vertex-model benchmark\n"));
  PetscCall(sf::RegisterSolverTypes());
  PetscInt evaluations = 50, steps = 2000, seed = 1;
  PetscReal time = 10;
  PetscBool spheroids = PETSC_TRUE;
  PetscOptionsBegin(PETSC_COMM_SELF, nullptr, "Vertex-model benchmark options", "");
  PetscCall(PetscOptionsInt("-bench_evaluations", "Energy + gradient evaluations per timing batch (x 20 for the composites)", "",
                            evaluations, &evaluations, nullptr));
  PetscCall(PetscOptionsInt("-bench_steps", "FIRE iterations and overdamped steps timed per composite", "", steps, &steps, nullptr));
  PetscCall(PetscOptionsInt("-seed", "Seed of the tissues and networks", "", seed, &seed, nullptr));
  PetscCall(PetscOptionsReal("-bench_time", "Time (t0) of timed standalone-spheroid dynamics", "", time, &time, nullptr));
  PetscCall(PetscOptionsBool("-bench_spheroids", "Time the standalone spheroids (R = 4.77 and 6) before the composites", "", spheroids,
                             &spheroids, nullptr));
  PetscOptionsEnd();
  if (spheroids)
    for (double radius : {4.77, 6.0}) PetscCall(time_spheroid(radius, evaluations, time, static_cast<std::uint64_t>(seed)));
  PetscCall(PetscPrintf(PETSC_COMM_SELF, "%s kernels\n", SF_KERNELS));
  PetscCall(time_composite(1, 4.77, steps, 20 * evaluations, static_cast<std::uint64_t>(seed)));
  PetscCall(time_composite(8, 3.0, steps, 20 * evaluations, static_cast<std::uint64_t>(seed)));
  PetscCall(time_mesh_upkeep(static_cast<std::uint64_t>(seed)));
  PetscCall(PetscFinalize());
  return 0;
}
