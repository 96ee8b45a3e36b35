// Shifted Newton (TAO type "snewton"): from an indefinite start it reaches the analytic minimum
// of a double well, and it relaxes a sheared network to a tight gradient with either step
// control; bad parameters are refused by name.
#include <gtest/gtest.h>
#include <petsctao.h>

#include <cmath>
#include <string>

#include "scene/fiber_scene.hpp"
#include "solve/relaxer.hpp"
#include "solve/shifted_newton.hpp"

namespace {

using namespace sf;

// f(x) = sum_i (x_i^2 - 1)^2 / 4 with minima at x_i = +-1; f'' = 3 x^2 - 1 < 0 for |x| < 0.577.
PetscErrorCode DoubleWell(Tao, Vec X, PetscReal *f, Vec G, void *)
{
  const PetscScalar *x;
  PetscScalar *g;
  PetscInt n;
  PetscFunctionBeginUser;
  PetscCall(VecGetLocalSize(X, &n));
  PetscCall(VecGetArrayRead(X, &x));
  PetscCall(VecGetArray(G, &g));
  *f = 0;
  for (PetscInt i = 0; i < n; ++i) {
    const PetscReal s = x[i] * x[i] - 1.0;
    *f += 0.25 * s * s;
    g[i] = x[i] * s;
  }
  PetscCall(VecRestoreArray(G, &g));
  PetscCall(VecRestoreArrayRead(X, &x));
  PetscFunctionReturn(0);
}

PetscErrorCode DoubleWellHessian(Tao, Vec X, Mat H, Mat, void *)
{
  const PetscScalar *x;
  PetscInt n;
  PetscFunctionBeginUser;
  PetscCall(VecGetLocalSize(X, &n));
  PetscCall(VecGetArrayRead(X, &x));
  for (PetscInt i = 0; i < n; ++i) PetscCall(MatSetValue(H, i, i, 3.0 * x[i] * x[i] - 1.0, INSERT_VALUES));
  PetscCall(VecRestoreArrayRead(X, &x));
  PetscCall(MatAssemblyBegin(H, MAT_FINAL_ASSEMBLY));
  PetscCall(MatAssemblyEnd(H, MAT_FINAL_ASSEMBLY));
  PetscFunctionReturn(0);
}

// A Hessian no shift up to 1e12 makes positive definite.
PetscErrorCode HopelessHessian(Tao, Vec, Mat H, Mat, void *)
{
  PetscInt n;
  PetscFunctionBeginUser;
  PetscCall(MatGetSize(H, &n, nullptr));
  for (PetscInt i = 0; i < n; ++i) PetscCall(MatSetValue(H, i, i, -1e14, INSERT_VALUES));
  PetscCall(MatAssemblyBegin(H, MAT_FINAL_ASSEMBLY));
  PetscCall(MatAssemblyEnd(H, MAT_FINAL_ASSEMBLY));
  PetscFunctionReturn(0);
}

PetscErrorCode SolveDoubleWell(const char *options, Vec *solution, ShiftedNewtonStats *stats, TaoConvergedReason *reason,
                               PetscErrorCode (*hessian)(Tao, Vec, Mat, Mat, void *) = DoubleWellHessian)
{
  const PetscInt n = 6;
  Mat H;
  Tao tao;
  PetscFunctionBeginUser;
  PetscCall(RegisterShiftedNewtonTao());
  PetscCall(PetscOptionsClear(nullptr));
  PetscCall(PetscOptionsInsertString(nullptr, options));
  PetscCall(VecCreateSeq(PETSC_COMM_SELF, n, solution));
  for (PetscInt i = 0; i < n; ++i) PetscCall(VecSetValue(*solution, i, i % 2 ? 0.3 : -0.2, INSERT_VALUES));
  PetscCall(VecAssemblyBegin(*solution));
  PetscCall(VecAssemblyEnd(*solution));
  PetscCall(MatCreateSeqAIJ(PETSC_COMM_SELF, n, n, 1, nullptr, &H));
  PetscCall(TaoCreate(PETSC_COMM_SELF, &tao));
  PetscCall(TaoSetType(tao, "snewton"));
  PetscCall(TaoSetSolution(tao, *solution));
  PetscCall(TaoSetObjectiveAndGradient(tao, nullptr, DoubleWell, nullptr));
  PetscCall(TaoSetHessian(tao, H, H, hessian, nullptr));
  PetscCall(TaoSetTolerances(tao, 1e-12, 0.0, 0.0));
  PetscCall(TaoSetFromOptions(tao));
  PetscCall(TaoSolve(tao));
  PetscCall(TaoGetConvergedReason(tao, reason));
  PetscCall(TaoShiftedNewtonGetStats(tao, stats));
  PetscCall(TaoDestroy(&tao));
  PetscCall(MatDestroy(&H));
  PetscCall(PetscOptionsClear(nullptr));
  PetscFunctionReturn(0);
}

class ShiftedNewtonDoubleWell : public ::testing::TestWithParam<const char *> {};

TEST_P(ShiftedNewtonDoubleWell, LeavesTheIndefiniteRegionForTheNearestMinimum)
{
  Vec x;
  ShiftedNewtonStats stats;
  TaoConvergedReason reason;
  ASSERT_EQ(SolveDoubleWell(GetParam(), &x, &stats, &reason), 0);
  EXPECT_EQ(reason, TAO_CONVERGED_GATOL);
  EXPECT_GT(stats.indefinite, 0) << "the start is a region of negative curvature: a shift must have been needed";
  const PetscScalar *a;
  ASSERT_EQ(VecGetArrayRead(x, &a), 0);
  // Downhill from +0.3 is +1 and from -0.2 is -1 (f' = x (x^2 - 1)).
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(a[i], i % 2 ? 1.0 : -1.0, 1e-10) << "entry " << i;
  ASSERT_EQ(VecRestoreArrayRead(x, &a), 0);
  ASSERT_EQ(VecDestroy(&x), 0);
}

INSTANTIATE_TEST_SUITE_P(Globalizations, ShiftedNewtonDoubleWell,
                         ::testing::Values("-tao_snewton_globalization ratio", "-tao_snewton_globalization linesearch",
                                           "-tao_snewton_chord_steps 3"));

TEST(ShiftedNewton, EndsWithAReasonWhenNoShiftMakesTheHessianDefinite)
{
  Vec x;
  ShiftedNewtonStats stats;
  TaoConvergedReason reason;
  ASSERT_EQ(SolveDoubleWell("", &x, &stats, &reason, HopelessHessian), 0);
  EXPECT_EQ(reason, TAO_DIVERGED_LS_FAILURE);
  EXPECT_TRUE(stats.shift_exhausted);
  EXPECT_GT(stats.final_shift, 1e12);
  ASSERT_EQ(VecDestroy(&x), 0);
}

TEST(ShiftedNewton, RefusesBadParametersByName)
{
  for (const char *bad : {"-tao_snewton_shift_min 0", "-tao_snewton_shift_grow 1", "-tao_snewton_shift_shrink 1.5",
                          "-tao_snewton_max_step -1", "-tao_snewton_chord_steps -2"}) {
    Vec x;
    ShiftedNewtonStats stats;
    TaoConvergedReason reason;
    PetscCallVoid(PetscPushErrorHandler(PetscReturnErrorHandler, nullptr));
    const PetscErrorCode ierr = SolveDoubleWell(bad, &x, &stats, &reason);
    PetscCallVoid(PetscPopErrorHandler());
    EXPECT_EQ(ierr, PETSC_ERR_ARG_OUTOFRANGE) << bad;
    (void)PetscOptionsClear(nullptr);
    (void)VecDestroy(&x);
  }
}

// A 12^3 intact network sheared to gamma = 0.02 with free nodes left in place: compressed
// straight fibers make the starting Hessian indefinite.
TEST(ShiftedNewton, RelaxesAShearedNetworkToATightGradient)
{
  double energies[2];
  int k = 0;
  for (const char *glob : {"ratio", "linesearch"}) {
    SceneSpec scene_spec;
    scene_spec.network.L = 12;
    FiberScene scene = build_fiber_scene(scene_spec, 4);
    apply_boundary_shear(scene.network, 0.02, scene.energy->positions());
    RelaxSpec spec;
    spec.criterion = Criterion::Gradient;
    RelaxStats stats;
    ShiftedNewtonStats sn;
    const std::string options = std::string("-tao_type snewton -tao_gatol 1e-10 -mat_cholmod_print 0 -tao_snewton_globalization ") + glob;
    ASSERT_EQ(PetscOptionsClear(nullptr), 0);
    ASSERT_EQ(PetscOptionsInsertString(nullptr, options.c_str()), 0);
    {
      Relaxer relaxer(*scene.energy, spec);
      ASSERT_EQ(relaxer.setup(), 0);
      ASSERT_EQ(relaxer.relax(&stats), 0);
      ASSERT_EQ(TaoShiftedNewtonGetStats(relaxer.tao(), &sn), 0);
    }
    ASSERT_EQ(PetscOptionsClear(nullptr), 0);
    EXPECT_EQ(stats.reason, TAO_CONVERGED_GATOL) << glob;
    EXPECT_LE(stats.gnorm, 1e-10) << glob;
    EXPECT_GT(sn.indefinite, 0) << glob << ": the sheared start is indefinite";
    energies[k++] = stats.energy;
  }
  // Both step controls find minima of the same energy here (buckling may pick either side, at
  // equal energy by symmetry of each buckled fiber).
  EXPECT_NEAR(energies[0], energies[1], 1e-6 * energies[0]);
}

} // namespace
