// Relaxation driver: the paper's energy criterion stops exactly at a check, the gradient
// criterion reaches its tolerance, iteration caps end a solve with a clear reason, and the
// Newton polish stage takes a first-order result to a tight gradient.
#include <gtest/gtest.h>
#include <petsctao.h>

#include <cmath>

#include "scene/fiber_scene.hpp"
#include "solve/relaxer.hpp"

namespace {

using namespace sf;

// A 12^3 intact network sheared to gamma = 0.02 with free nodes left in place: the start of
// a real strain increment, small enough for a unit test.
FiberScene sheared_scene()
{
  SceneSpec spec;
  spec.network.L = 12;
  FiberScene scene = build_fiber_scene(spec, 4);
  apply_boundary_shear(scene.network, 0.02, scene.energy->positions());
  return scene;
}

PetscErrorCode relax(FiberScene &scene, const RelaxSpec &spec, const char *options, RelaxStats *stats)
{
  PetscFunctionBeginUser;
  PetscCall(PetscOptionsClear(nullptr));
  PetscCall(PetscOptionsInsertString(nullptr, options));
  {
    Relaxer relaxer(*scene.energy, spec);
    PetscCall(relaxer.setup());
    PetscCall(relaxer.relax(stats));
  }
  PetscCall(PetscOptionsClear(nullptr));
  PetscFunctionReturn(0);
}

TEST(Relaxer, EnergyCriterionStopsAtACheck)
{
  FiberScene scene = sheared_scene();
  RelaxSpec spec; // paper: every 1000 iterations, |dE| < 1e-5 or |dE|/|E| < 1e-3
  spec.check_interval = 200;
  RelaxStats stats;
  ASSERT_EQ(relax(scene, spec, "-tao_type fire", &stats), 0);
  EXPECT_EQ(stats.reason, TAO_CONVERGED_USER);
  EXPECT_GT(stats.iterations, 0);
  EXPECT_EQ(stats.iterations % 200, 0) << "the criterion is only assessed every check_interval iterations";
}

TEST(Relaxer, GradientCriterionReachesTolerance)
{
  FiberScene scene = sheared_scene();
  RelaxSpec spec;
  spec.criterion = Criterion::Gradient;
  RelaxStats stats;
  ASSERT_EQ(relax(scene, spec, "-tao_type fire -tao_gatol 1e-6", &stats), 0);
  EXPECT_EQ(stats.reason, TAO_CONVERGED_GATOL);
  EXPECT_LE(stats.gnorm, 1e-6);
  // The reported energy is the energy at the reported positions.
  EXPECT_NEAR(stats.energy, scene.energy->group_energy(TermGroup::Fiber), 1e-12 * std::fabs(stats.energy));
}

TEST(Relaxer, IterationCapEndsWithReason)
{
  FiberScene scene = sheared_scene();
  RelaxSpec spec;
  spec.criterion = Criterion::Gradient;
  RelaxStats stats;
  ASSERT_EQ(relax(scene, spec, "-tao_type fire -tao_gatol 1e-14 -tao_max_it 37", &stats), 0);
  EXPECT_EQ(stats.reason, TAO_DIVERGED_MAXITS);
  EXPECT_EQ(stats.iterations, 37);
  EXPECT_FALSE(stats.converged());
  EXPECT_EQ(stats.reason_name(), "DIVERGED_MAXITS");
}

TEST(Relaxer, NewtonPolishReachesTightGradient)
{
  FiberScene scene = sheared_scene();
  RelaxSpec spec;
  spec.criterion = Criterion::Gradient;
  spec.polish = true;
  spec.hessian_shift = 1e-9;
  RelaxStats stats;
  ASSERT_EQ(relax(scene, spec,
                  "-tao_type fire -tao_gatol 1e-4 -polish_tao_type nls -polish_tao_gatol 1e-9 "
                  "-polish_tao_nls_ksp_type preonly -polish_tao_nls_pc_type cholesky "
                  "-polish_tao_nls_pc_factor_mat_solver_type mumps -polish_tao_max_it 200",
                  &stats),
            0);
  EXPECT_EQ(stats.reason, TAO_CONVERGED_GATOL);
  EXPECT_LE(stats.gnorm, 1e-9);
  EXPECT_GT(stats.polish_iterations, 0);
}

} // namespace
