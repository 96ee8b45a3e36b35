// FIRE 2.0 TAO type: convergence on a quadratic and Rosenbrock, iteration cap, NaN handling,
// the displacement safeguard, option validation and the once-per-iteration update hook.
#include "solve/fire.hpp"

#include <gtest/gtest.h>
#include <petsctao.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <vector>

namespace {

// Test objectives: an anisotropic quadratic 0.5 sum k_i (x_i - c_i)^2, or independent copies of
// the 2D Rosenbrock function on consecutive pairs of entries.
struct Problem {
  bool rosenbrock = false;
  std::vector<PetscReal> k, c;
  PetscInt evals = 0;
  PetscInt nan_from = -1;        // from this evaluation on, return NaN (-1: never)
  PetscReal cone = 0.0;          // adds cone |x_0..2 - c_0..2|: a kink at the minimum of node 0
  std::vector<PetscReal> last_x; // previous evaluation point
  PetscReal max_move = 0.0;      // largest per-node (triple) move between evaluation points
};

PetscErrorCode FormFunctionGradient(Tao, Vec X, PetscReal *f, Vec G, void *ctx)
{
  auto *p = static_cast<Problem *>(ctx);
  const PetscScalar *x;
  PetscScalar *g;
  PetscInt n;

  PetscFunctionBegin;
  PetscCall(VecGetLocalSize(X, &n));
  PetscCall(VecGetArrayRead(X, &x));
  PetscCall(VecGetArray(G, &g));
  *f = 0.0;
  if (p->rosenbrock) {
    for (PetscInt i = 0; i < n; i += 2) {
      const PetscReal a = x[i], b = x[i + 1], r = b - a * a;
      *f += (1 - a) * (1 - a) + 100 * r * r;
      g[i]     = -2 * (1 - a) - 400 * a * r;
      g[i + 1] = 200 * r;
    }
  } else {
    for (PetscInt i = 0; i < n; ++i) {
      *f += 0.5 * p->k[i] * (x[i] - p->c[i]) * (x[i] - p->c[i]);
      g[i] = p->k[i] * (x[i] - p->c[i]);
    }
  }
  if (p->cone > 0) { // the subgradient 0 at the tip
    const PetscReal d[3] = {x[0] - p->c[0], x[1] - p->c[1], x[2] - p->c[2]};
    const PetscReal r = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    *f += p->cone * r;
    for (int j = 0; j < 3 && r > 0; ++j) g[j] += p->cone * d[j] / r;
  }
  if (!p->last_x.empty()) {
    for (PetscInt i = 0; i < n; i += 3) {
      PetscReal s = 0.0;
      for (PetscInt j = i; j < i + 3; ++j) s += (x[j] - p->last_x[j]) * (x[j] - p->last_x[j]);
      p->max_move = PetscMax(p->max_move, std::sqrt(s));
    }
  }
  p->last_x.assign(x, x + n);
  PetscCall(VecRestoreArray(G, &g));
  PetscCall(VecRestoreArrayRead(X, &x));
  if (p->nan_from >= 0 && p->evals >= p->nan_from) *f = std::numeric_limits<PetscReal>::quiet_NaN();
  ++p->evals;
  PetscFunctionReturn(0);
}

// Quadratic with k from 0.1 to 10 and centres c_i = sin(i).
Problem Quadratic(PetscInt n)
{
  Problem p;
  for (PetscInt i = 0; i < n; ++i) {
    p.k.push_back(0.1 * std::pow(100.0, (PetscReal)i / (n - 1)));
    p.c.push_back(std::sin((PetscReal)i));
  }
  return p;
}

// Fire Tao (options read from the database) on problem p from x0.
PetscErrorCode CreateFire(Problem *p, const std::vector<PetscReal> &x0, Vec *x, Tao *tao)
{
  PetscFunctionBegin;
  PetscCall(sf::RegisterFireTao());
  PetscCall(VecCreateSeq(PETSC_COMM_SELF, (PetscInt)x0.size(), x));
  for (PetscInt i = 0; i < (PetscInt)x0.size(); ++i) PetscCall(VecSetValue(*x, i, x0[i], INSERT_VALUES));
  PetscCall(VecAssemblyBegin(*x));
  PetscCall(VecAssemblyEnd(*x));
  if (!*tao) PetscCall(TaoCreate(PETSC_COMM_SELF, tao));
  PetscCall(TaoSetType(*tao, "fire"));
  PetscCall(TaoSetSolution(*tao, *x));
  PetscCall(TaoSetObjectiveAndGradient(*tao, nullptr, FormFunctionGradient, p));
  PetscFunctionReturn(0);
}

struct Outcome {
  TaoConvergedReason reason = TAO_CONTINUE_ITERATING;
  PetscInt iterations = 0;
  std::vector<PetscReal> x;
  sf::FireStats stats{};
};

PetscErrorCode Finish(Tao *tao, Vec *x, Outcome *out)
{
  const PetscScalar *a;
  PetscInt n;

  PetscFunctionBegin;
  PetscCall(TaoGetConvergedReason(*tao, &out->reason));
  PetscCall(TaoGetIterationNumber(*tao, &out->iterations));
  PetscCall(sf::TaoFireGetStats(*tao, &out->stats));
  PetscCall(VecGetLocalSize(*x, &n));
  PetscCall(VecGetArrayRead(*x, &a));
  out->x.assign(a, a + n);
  PetscCall(VecRestoreArrayRead(*x, &a));
  PetscCall(TaoDestroy(tao));
  PetscCall(VecDestroy(x));
  PetscFunctionReturn(0);
}

// FIRE on problem p from x = 0 with the options database as it is (gatol 1e-10), at most max_it
// iterations if given.
PetscErrorCode SolveQuadratic(Problem *p, Outcome *out, PetscInt max_it = -1)
{
  Vec x;
  Tao tao = nullptr;

  PetscFunctionBegin;
  PetscCall(CreateFire(p, std::vector<PetscReal>(p->k.size(), 0.0), &x, &tao));
  PetscCall(TaoSetFromOptions(tao));
  PetscCall(TaoSetTolerances(tao, 1e-10, PETSC_DEFAULT, PETSC_DEFAULT));
  if (max_it > 0) PetscCall(TaoSetMaximumIterations(tao, max_it));
  PetscCall(TaoSolve(tao));
  PetscCall(Finish(&tao, &x, out));
  PetscFunctionReturn(0);
}

TEST(Fire, MinimisesAnisotropicQuadratic)
{
  Problem p = Quadratic(30);
  Outcome out;
  ASSERT_EQ(SolveQuadratic(&p, &out), 0);
  EXPECT_EQ(out.reason, TAO_CONVERGED_GATOL);
  for (size_t i = 0; i < p.c.size(); ++i) EXPECT_NEAR(out.x[i], p.c[i], 1e-9) << "entry " << i;
}

// The quadratic with a cone on node 0; |grad f| stays ~1 at the kink, so the solve ends at the
// cap or by the uphill-step limit.
PetscErrorCode SolveKinked(PetscBool local_power, Outcome *out)
{
  Problem p = Quadratic(30);

  PetscFunctionBegin;
  p.cone = 1.0;
  PetscCall(PetscOptionsSetValue(nullptr, "-tao_fire_local_power", local_power ? "1" : "0"));
  PetscCall(SolveQuadratic(&p, out, 20000));
  PetscCall(PetscOptionsClearValue(nullptr, "-tao_fire_local_power"));
  PetscFunctionReturn(0);
}

// Largest distance of the smooth entries (all but node 0) from their minimum.
PetscReal SmoothError(const Outcome &out)
{
  const Problem p = Quadratic(30);
  PetscReal worst = 0;
  for (size_t i = 3; i < p.c.size(); ++i) worst = std::max(worst, std::abs(out.x[i] - p.c[i]));
  return worst;
}

TEST(Fire, LocalPowerTestRelaxesPastAKink)
{
  Outcome global, local;
  ASSERT_EQ(SolveKinked(PETSC_FALSE, &global), 0);
  ASSERT_EQ(SolveKinked(PETSC_TRUE, &local), 0);
  // The global power test restarts the whole system at every overshoot of the kinked node.
  std::cout << "kinked quadratic: global power error " << SmoothError(global) << " after " << global.iterations
            << " iterations, local " << SmoothError(local) << " after " << local.iterations << "\n";
  EXPECT_GT(SmoothError(global), 1e-3);
  EXPECT_LT(SmoothError(local), 1e-8);
  EXPECT_GT(local.stats.node_restarts, 0);
  for (int j = 0; j < 3; ++j) EXPECT_NEAR(local.x[j], Quadratic(30).c[j], 1e-3);
}

PetscErrorCode SolveRosenbrock(PetscInt max_it, Outcome *out)
{
  Problem p;
  Vec x;
  Tao tao = nullptr;

  PetscFunctionBegin;
  p.rosenbrock = true;
  // Set before the type: FIRE must keep a user's iteration cap.
  PetscCall(TaoCreate(PETSC_COMM_SELF, &tao));
  if (max_it > 0) PetscCall(TaoSetMaximumIterations(tao, max_it));
  PetscCall(CreateFire(&p, {-1.2, 1, -1.2, 1, -1.2, 1}, &x, &tao));
  PetscCall(TaoSetFromOptions(tao));
  PetscCall(TaoSetTolerances(tao, 1e-8, PETSC_DEFAULT, PETSC_DEFAULT));
  PetscCall(TaoSolve(tao));
  PetscCall(Finish(&tao, &x, out));
  PetscFunctionReturn(0);
}

TEST(Fire, MinimisesRosenbrock)
{
  Outcome out;
  ASSERT_EQ(SolveRosenbrock(0, &out), 0);
  EXPECT_EQ(out.reason, TAO_CONVERGED_GATOL);
  for (PetscReal xi : out.x) EXPECT_NEAR(xi, 1.0, 1e-6);
  EXPECT_GT(out.stats.backoffs, 0);
}

TEST(Fire, StopsAtIterationCap)
{
  Outcome out;
  ASSERT_EQ(SolveRosenbrock(50, &out), 0);
  EXPECT_EQ(out.reason, TAO_DIVERGED_MAXITS);
  EXPECT_EQ(out.iterations, 50);
}

PetscErrorCode SolveWithNaN(Outcome *out)
{
  Problem p = Quadratic(30);

  PetscFunctionBegin;
  p.nan_from = 5;
  PetscCall(SolveQuadratic(&p, out));
  PetscFunctionReturn(0);
}

TEST(Fire, StopsOnNaN)
{
  Outcome out;
  ASSERT_EQ(SolveWithNaN(&out), 0);
  EXPECT_EQ(out.reason, TAO_DIVERGED_NAN);
  EXPECT_EQ(out.iterations, 5); // the 6th evaluation follows iteration 5
}

PetscErrorCode SolveSteep(Problem *p, Outcome *out)
{
  Vec x;
  Tao tao = nullptr;

  PetscFunctionBegin;
  PetscCall(CreateFire(p, std::vector<PetscReal>(30, 5.0), &x, &tao));
  PetscCall(PetscOptionsSetValue(nullptr, "-tao_fire_max_step", "0.01"));
  PetscCall(TaoSetFromOptions(tao));
  PetscCall(PetscOptionsClearValue(nullptr, "-tao_fire_max_step"));
  PetscCall(TaoSolve(tao));
  PetscCall(Finish(&tao, &x, out));
  PetscFunctionReturn(0);
}

TEST(Fire, LimitsDisplacementPerNode)
{
  Problem p;
  p.k.assign(30, 1e4);
  p.c.assign(30, 0.0);
  Outcome out;
  ASSERT_EQ(SolveSteep(&p, &out), 0);
  EXPECT_EQ(out.reason, TAO_CONVERGED_GATOL);
  EXPECT_LE(p.max_move, 0.01 + 1e-12);
  EXPECT_GT(out.stats.displacement_limited_steps, 500); // |x0| per node is 8.7
  for (PetscReal xi : out.x) EXPECT_NEAR(xi, 0.0, 1e-10);
}

// Returns the error code of TaoSetFromOptions with -tao_fire_<name> <value>.
PetscErrorCode SetFromOptionsWith(const char *name, const char *value, PetscErrorCode *result)
{
  Problem p = Quadratic(30);
  Vec x;
  Tao tao = nullptr;

  PetscFunctionBegin;
  PetscCall(CreateFire(&p, std::vector<PetscReal>(30, 0.0), &x, &tao));
  PetscCall(PetscOptionsSetValue(nullptr, name, value));
  PetscCall(PetscPushErrorHandler(PetscReturnErrorHandler, nullptr));
  *result = TaoSetFromOptions(tao);
  PetscCall(PetscPopErrorHandler());
  PetscCall(PetscOptionsClearValue(nullptr, name));
  PetscCall(TaoDestroy(&tao));
  PetscCall(VecDestroy(&x));
  PetscFunctionReturn(0);
}

TEST(Fire, RejectsInvalidOptions)
{
  PetscErrorCode result = 0;
  ASSERT_EQ(SetFromOptionsWith("-tao_fire_dt_max", "-1", &result), 0);
  EXPECT_NE(result, 0);
  ASSERT_EQ(SetFromOptionsWith("-tao_fire_f_dec", "1.5", &result), 0);
  EXPECT_NE(result, 0);
  ASSERT_EQ(SetFromOptionsWith("-tao_fire_dt_max", "0.001", &result), 0); // dt_start, dt_min follow
  EXPECT_EQ(result, 0);
}

PetscErrorCode StatsOfOtherType(PetscErrorCode *result)
{
  Tao tao;
  sf::FireStats stats;

  PetscFunctionBegin;
  PetscCall(TaoCreate(PETSC_COMM_SELF, &tao));
  PetscCall(TaoSetType(tao, TAOLMVM));
  PetscCall(PetscPushErrorHandler(PetscReturnErrorHandler, nullptr));
  *result = sf::TaoFireGetStats(tao, &stats);
  PetscCall(PetscPopErrorHandler());
  PetscCall(TaoDestroy(&tao));
  PetscFunctionReturn(0);
}

TEST(Fire, StatsRequireFireType)
{
  PetscErrorCode result = 0;
  ASSERT_EQ(StatsOfOtherType(&result), 0);
  EXPECT_NE(result, 0);
}

// Update hook: counts calls and, at iteration 200, moves the quadratic's minimum to c + 1.
struct HookCtx {
  Problem *problem;
  PetscInt calls = 0;
};

PetscErrorCode MoveMinimum(Tao, PetscInt it, void *ctx)
{
  auto *h = static_cast<HookCtx *>(ctx);

  PetscFunctionBegin;
  ++h->calls;
  if (it == 200)
    for (PetscReal &ci : h->problem->c) ci += 1.0;
  PetscFunctionReturn(0);
}

PetscErrorCode SolveWithHook(Problem *p, HookCtx *hook, Outcome *out)
{
  Vec x;
  Tao tao = nullptr;

  PetscFunctionBegin;
  PetscCall(CreateFire(p, std::vector<PetscReal>(p->k.size(), 0.0), &x, &tao));
  PetscCall(TaoSetUpdate(tao, MoveMinimum, hook));
  PetscCall(TaoSetTolerances(tao, 1e-10, PETSC_DEFAULT, PETSC_DEFAULT));
  PetscCall(TaoSolve(tao));
  PetscCall(Finish(&tao, &x, out));
  PetscFunctionReturn(0);
}

TEST(Fire, CallsUpdateHookOncePerIteration)
{
  Problem p = Quadratic(30);
  HookCtx hook{&p};
  Outcome out;
  ASSERT_EQ(SolveWithHook(&p, &hook, &out), 0);
  EXPECT_EQ(out.reason, TAO_CONVERGED_GATOL);
  EXPECT_GT(out.iterations, 200);
  EXPECT_EQ(hook.calls, out.iterations);
  for (size_t i = 0; i < p.c.size(); ++i) EXPECT_NEAR(out.x[i], p.c[i], 1e-9) << "entry " << i;
}

} // namespace
