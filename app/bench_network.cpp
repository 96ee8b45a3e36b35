// Benchmark of the fiber-network hot paths on the full 32^3 intact network (prints figures;
// never a test), for each node ordering. Options: -bench_evaluations N,
// -bench_fire_iterations N, plus the scene options (-network_p, -seed, ...). The per-step
// solver comparison is in jobs/bench-network and jobs/solver-crosscheck.sh.
#include <petsctao.h>
#include <sys/resource.h>

#include <cstdio>
#include <string>
#include <vector>

#include "bench_shared.hpp"
#include "core/rng.hpp"
#include "network/ordering.hpp"
#include "protocol/shear_run.hpp"
#include "scene/fiber_scene.hpp"
#include "solve/solver_types.hpp"
#include "solve/relaxer.hpp"

namespace {

// Small seeded perturbation so that no kernel sees the special straight-lattice values.
void perturb(sf::Energy &energy, double amplitude)
{
  sf::Rng rng(12345, 99);
  for (int node : energy.layout().node_of_dof)
    for (int c = 0; c < 3; ++c) energy.positions()[3 * node + c] += rng.uniform(-amplitude, amplitude);
}

PetscErrorCode time_kernels(const sf::SceneSpec &spec, PetscInt evaluations)
{
  PetscFunctionBeginUser;
  sf::FiberScene scene = sf::build_fiber_scene(spec, sf::realisation_seed(spec.seed, 0));
  sf::Energy &energy = *scene.energy;
  perturb(energy, 0.05);
  Vec x, g;
  PetscCall(energy.create_vector(&x));
  PetscCall(VecDuplicate(x, &g));
  PetscCall(energy.gather(x));
  PetscReal f;
  PetscCall(energy.objective_gradient(x, &f, g)); // warm-up
  double t0 = now();
  for (PetscInt i = 0; i < evaluations; ++i) PetscCall(energy.objective_gradient(x, &f, g));
  const double eval = (now() - t0) / evaluations;
  // The fiber group's terms alone and the stretching and bending kernels on their own (node-
  // indexed, no PETSc vectors): what limits an evaluation, and what fusing the parts saves.
  // (Through the group, so that the program also builds against older trees; bench-kernels.)
  std::vector<double> grad(energy.positions().size());
  auto time_terms = [&](const std::vector<const sf::Term *> &terms) {
    const double start = now();
    for (PetscInt i = 0; i < evaluations; ++i)
      for (const sf::Term *term : terms) term->energy_gradient(scene.network.box, energy.positions().data(), grad.data());
    return (now() - start) / evaluations;
  };
  std::vector<const sf::Term *> fiber_group;
  for (const auto &term : energy.terms())
    if (term->group() == sf::TermGroup::Fiber) fiber_group.push_back(term.get());
  const double fused = time_terms(fiber_group), stretch = time_terms({scene.stretch}), bend = time_terms({scene.bend});

  Mat H;
  t0 = now();
  PetscCall(energy.create_hessian(&H));
  const double pattern = now() - t0;
  PetscCall(energy.hessian(x, H)); // first assembly fixes the structure
  const int reps = 20;
  t0 = now();
  for (int i = 0; i < reps; ++i) PetscCall(energy.hessian(x, H));
  const double assembly = (now() - t0) / reps;
  MatInfo info;
  PetscCall(MatGetInfo(H, MAT_LOCAL, &info));

  // Incomplete Cholesky of the shifted Hessian: the factorisation the Newton presets use,
  // whose fill and cost depend on the DOF ordering.
  PC pc;
  PetscCall(PCCreate(PETSC_COMM_SELF, &pc));
  PetscCall(PCSetType(pc, PCICC));
  PetscCall(PCFactorSetShiftType(pc, MAT_SHIFT_POSITIVE_DEFINITE));
  PetscCall(PCSetOperators(pc, H, H));
  t0 = now();
  PetscCall(PCSetUp(pc));
  const double icc = now() - t0;
  PetscCall(PCDestroy(&pc));

  PetscCall(PetscPrintf(PETSC_COMM_SELF,
                        "ordering %-8s  nodes %d  bonds %d  triplets %zu  dofs %d\n"
                        "  energy+gradient        %8.4f ms  (%.0f evaluations/s; fiber terms %.4f ms, alone: stretch %.4f ms, bend %.4f ms)\n"
                        "  Hessian pattern+prealloc %6.2f ms, values re-assembled in place %6.2f ms, nnz %.0f\n"
                        "  ICC(0) factorisation   %8.2f ms\n",
                        sf::node_ordering_name(sf::parse_node_ordering(spec.network.ordering)), scene.network.num_nodes(),
                        scene.network.num_bonds(), scene.network.triplets.size(), energy.layout().num_dofs(), 1e3 * eval,
                        1.0 / eval, 1e3 * fused, 1e3 * stretch, 1e3 * bend, 1e3 * pattern, 1e3 * assembly, info.nz_used, 1e3 * icc));
  PetscCall(MatDestroy(&H));
  PetscCall(VecDestroy(&x));
  PetscCall(VecDestroy(&g));
  PetscFunctionReturn(0);
}

PetscErrorCode time_fire_iterations(const sf::SceneSpec &spec, PetscInt iterations)
{
  PetscFunctionBeginUser;
  sf::FiberScene scene = sf::build_fiber_scene(spec, sf::realisation_seed(spec.seed, 0));
  sf::apply_boundary_shear(scene.network, 0.01, scene.energy->positions());
  sf::RelaxStats stats;
  PetscCall(time_fire(*scene.energy, iterations, &stats));
  PetscCall(PetscPrintf(PETSC_COMM_SELF, "  FIRE iteration          %8.4f ms  (%.0f iterations/s over %" PetscInt_FMT ")\n",
                        1e3 * stats.seconds / stats.iterations, stats.iterations / stats.seconds, stats.iterations));
  PetscFunctionReturn(0);
}

} // namespace

int main(int argc, char **argv)
{
  PetscCall(PetscInitialize(&argc, &argv, nullptr, "spherofiber network benchmark\n"));
  PetscCall(sf::RegisterSolverTypes());
  PetscInt evaluations = 2000, fire_iterations = 5000;
  PetscOptionsBegin(PETSC_COMM_SELF, nullptr, "Network benchmark options (and the scene options)", "");
  PetscCall(PetscOptionsInt("-bench_evaluations", "Energy + gradient evaluations timed", "", evaluations, &evaluations, nullptr));
  PetscCall(PetscOptionsInt("-bench_fire_iterations", "FIRE iterations timed", "", fire_iterations, &fire_iterations, nullptr));
  PetscOptionsEnd();
  sf::SceneSpec spec;
  PetscCall(sf::parse_scene_spec(PETSC_COMM_SELF, &spec));
  sf::validate_scene_spec(spec);
  PetscCall(PetscPrintf(PETSC_COMM_SELF, "spherofiber benchmark: intact network L = %g, p = %g, %s kernels\n", spec.network.L, spec.network.p,
                        SF_KERNELS));
  for (const char *ordering : {"natural", "nd", "random"}) {
    spec.network.ordering = ordering;
    PetscCall(time_kernels(spec, evaluations));
    PetscCall(time_fire_iterations(spec, fire_iterations));
  }
  rusage usage;
  getrusage(RUSAGE_SELF, &usage);
  PetscCall(PetscPrintf(PETSC_COMM_SELF, "peak memory (max RSS) %.1f MB\n", usage.ru_maxrss / 1024.0));
  PetscCall(PetscFinalize());
  return 0;
}
