// Benchmark of the vertex-model hot paths on standalone Voronoi spheroids (prints figures;
// never a test): energy + gradient of the three terms, and an overdamped forward-Euler step,
// for R = 4.77 and R = 6; then the overdamped step of the composite scenes 1 x R4.77 and 8 x R3. Options: -bench_evaluations N, -bench_steps N, -seed S.
#include <petscsys.h>

#include <memory>
#include <vector>

#include "core/rng.hpp"
#include "scene/spheroid_scene.hpp"
#include "solve/overdamped.hpp"
#include "tissue/vertex_terms.hpp"
#include "tissue/voronoi_tissue.hpp"

namespace {

double now()
{
  PetscLogDouble t;
  PetscTime(&t);
  return t;
}

PetscErrorCode time_spheroid(double radius, PetscInt evaluations, PetscInt steps, std::uint64_t seed)
{
  PetscFunctionBeginUser;
  const sf::Box box;
  sf::VoronoiTissue t = sf::build_voronoi_tissue(box, {{{0, 0, 0}, radius}}, seed);
  std::vector<std::unique_ptr<sf::Term>> terms;
  terms.push_back(std::make_unique<sf::CellVolumeTerm>(t.mesh, 0, 10.0, 1.0));
  terms.push_back(std::make_unique<sf::CellAreaTerm>(t.mesh, 0, 1.0, 5.0, 1.0));
  terms.push_back(std::make_unique<sf::BoundaryTensionTerm>(t.mesh, 0, 1.0));
  const int n = t.mesh.num_vertices;
  std::vector<double> g(3 * n);
  double t0 = now();
  for (PetscInt i = 0; i < evaluations; ++i)
    for (const auto &term : terms) term->energy_gradient(box, t.positions.data(), g.data());
  const double terms_only = (now() - t0) / evaluations;

  sf::Energy energy(box, std::move(terms),
                    sf::make_dof_layout(std::vector<std::uint8_t>(n, 0), std::vector<std::uint8_t>(n, 1)), t.positions);
  Vec x, grad;
  PetscCall(energy.create_vector(&x));
  PetscCall(VecDuplicate(x, &grad));
  PetscCall(energy.gather(x));
  PetscReal f;
  t0 = now();
  for (PetscInt i = 0; i < evaluations; ++i) PetscCall(energy.objective_gradient(x, &f, grad));
  const double eval = (now() - t0) / evaluations;
  PetscCall(VecDestroy(&x));
  PetscCall(VecDestroy(&grad));
  sf::OverdampedStats stats;
  PetscCall(sf::advance_overdamped(energy, {0.005, 1.0}, steps, &stats));
  PetscCall(PetscPrintf(PETSC_COMM_SELF,
                        "R = %.2f: %d cells, %d polygons, %d vertices\n"
                        "  energy+gradient (three terms)  %8.4f ms; through sf::Energy (PETSc vectors) %8.4f ms\n"
                        "  overdamped step               %8.4f ms  (%" PetscInt_FMT " steps, E %.4f -> %.4f)\n",
                        radius, t.mesh.num_cells(), t.mesh.num_polygons(), n, 1e3 * terms_only, 1e3 * eval,
                        1e3 * stats.seconds / steps, steps, stats.energy_start, stats.energy_end));
  PetscFunctionReturn(0);
}

// The composite scene of the paper (1 x R4.77 or 8 x R3 in the 32^3 network, linkers assigned):
// one overdamped step of E_VM + E_FB + E_LS, without reconnection sweeps.
PetscErrorCode time_composite(int count, double radius, PetscInt steps, std::uint64_t seed)
{
  PetscFunctionBeginUser;
  sf::SceneSpec spec;
  spec.cavities = {count, radius};
  spec.spheroids.enabled = true;
  spec.spheroids.prerelax_time = 0;
  sf::SpheroidScene scene = sf::build_spheroid_scene(spec, seed);
  sf::OverdampedStats stats;
  PetscCall(sf::advance_overdamped(scene.energy(), {0.005, 1.0}, steps, &stats));
  PetscCall(PetscPrintf(PETSC_COMM_SELF,
                        "composite %d x R%.2f: %d vertices + %d fiber nodes, %zu linkers: overdamped step %8.4f ms (%" PetscInt_FMT " steps)\n",
                        count, radius, scene.mesh.num_vertices, scene.vertex_offset(), scene.linkers->linkers().size(),
                        1e3 * stats.seconds / steps, steps));
  PetscFunctionReturn(0);
}

} // namespace

int main(int argc, char **argv)
{
  PetscCall(PetscInitialize(&argc, &argv, nullptr, "spherofiber vertex-model benchmark\n"));
  PetscInt evaluations = 500, steps = 2000, seed = 1;
  PetscCall(PetscOptionsGetInt(nullptr, nullptr, "-bench_evaluations", &evaluations, nullptr));
  PetscCall(PetscOptionsGetInt(nullptr, nullptr, "-bench_steps", &steps, nullptr));
  PetscCall(PetscOptionsGetInt(nullptr, nullptr, "-seed", &seed, nullptr));
  for (double radius : {4.77, 6.0}) PetscCall(time_spheroid(radius, evaluations, steps, static_cast<std::uint64_t>(seed)));
  PetscCall(time_composite(1, 4.77, steps, static_cast<std::uint64_t>(seed)));
  PetscCall(time_composite(8, 3.0, steps, static_cast<std::uint64_t>(seed)));
  PetscCall(PetscFinalize());
  return 0;
}
