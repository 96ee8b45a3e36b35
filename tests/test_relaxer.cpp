// Relaxation driver: the paper's energy criterion stops exactly at a check, the gradient
// criterion reaches its tolerance, iteration caps end a solve with a clear reason, and the
// Newton polish stage takes a first-order result to a tight gradient; a stage split into
// several solves is checked on the stage's iteration count; a relaxed sheared network carries
// at least the stretching its unbroken plate-to-plate fibers must take.
#include <gtest/gtest.h>
#include <petsctao.h>

#include <cmath>
#include <map>
#include <set>

#include "scene/fiber_scene.hpp"
#include "solve/relaxer.hpp"

namespace {

using namespace sf;

// A 12^3 intact network sheared to gamma = 0.02 with free nodes left in place: the start of
// a real strain increment, small enough for a unit test. The literal construction: its
// plate-to-plate fibers make the increment well conditioned, which the solver tolerances
// below were set on.
FiberScene sheared_scene()
{
  SceneSpec spec;
  spec.network.L = 12;
  spec.network.construction = FiberConstruction::Literal;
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

// The lattice lines along (0, 1, 1) that survive dilution unbroken from the fixed layer
// z = -H/2 to z = +H/2 (counted here from the bond geometry alone).
int stretched_plate_to_plate_lines(const FiberNetwork &net)
{
  std::set<std::pair<int, int>> up_bond; // (lower node, upper node) of each (0, +-1, +-1) bond along (0, 1, 1)
  for (const auto &b : net.bonds) {
    const Vec3 d = net.box.delta(net.position[b[0]], net.position[b[1]]);
    if (std::fabs(d.x) > 1e-9 || std::fabs(d.y) < 1e-9 || d.y * d.z < 0) continue;
    up_bond.insert(d.z > 0 ? std::pair{b[0], b[1]} : std::pair{b[1], b[0]});
  }
  int lines = 0;
  for (int start = 0; start < net.num_nodes(); ++start) {
    if (!net.fixed[start] || net.position[start].z > 0) continue;
    int node = start;
    for (auto it = up_bond.lower_bound({node, -1}); it != up_bond.end() && it->first == node; it = up_bond.lower_bound({node, -1}))
      node = it->second;
    lines += net.fixed[node] && net.position[node].z > 0;
  }
  return lines;
}

// Independent derivation: a fiber of n = H/2 bonds joining (y, -H/2) to (y + H, H/2) has its
// ends moved to y +- gamma H/2 by the shear, whatever the free nodes do; its least stretching
// energy is that of a uniformly stretched chain, K_S (L(gamma) - L(0))^2 / (2 n) with
// L(gamma) = H sqrt((1 + gamma)^2 + 1). The relaxed network cannot go below the sum of these.
TEST(Relaxer, ShearedNetworkCarriesItsPlateToPlateFibers)
{
  SceneSpec spec;
  spec.network.L = 16;
  FiberScene scene = build_fiber_scene(spec, 4);
  const int lines = stretched_plate_to_plate_lines(scene.network);
  ASSERT_GT(lines, 0) << "the test needs at least one unbroken line at p = 0.91";
  const double gamma = 0.02, H = scene.network.box.H, n = H / 2;
  apply_boundary_shear(scene.network, gamma, scene.energy->positions());
  RelaxSpec relax_spec; // the paper's energy criterion
  RelaxStats stats;
  ASSERT_EQ(relax(scene, relax_spec, "-tao_type fire", &stats), 0);
  ASSERT_EQ(stats.reason, TAO_CONVERGED_USER);
  const double extension = H * std::sqrt((1 + gamma) * (1 + gamma) + 1) - H * std::sqrt(2.0);
  const double floor = lines * spec.network.ks * extension * extension / (2 * n);
  const double energy = scene.energy->group_energy(TermGroup::Fiber);
  EXPECT_GE(energy, floor * (1 - 1e-9));
  // The rest of this sub-isostatic network (z = 3.6) is floppy at first order, so the floor is
  // nearly all of it: 0.6 % more here (18 lines), 0.3-1.7 % on L = 32 networks (docs/design/network.md).
  EXPECT_LE(energy, 1.05 * floor);
}

// A stage whose solves are interrupted every 70 iterations (as a reconnection interrupts FIRE)
// with check_interval 200. Each solve alone never reaches a check; given the interrupted
// solve's clock, the stage is checked at its own multiples of 200 against its own last check,
// and ends at the first of them where the paper's criterion holds.
struct InterruptedStage {
  bool converged = false;
  long iterations = 0;
  std::map<long, double> checked; // stage iteration -> E_FB there
  double final_energy = 0;
};

PetscErrorCode run_interrupted_stage(bool keep_clock, InterruptedStage *out)
{
  FiberScene scene = sheared_scene();
  RelaxSpec spec;
  spec.check_interval = 200;
  Relaxer::StageClock clock;
  PetscFunctionBeginUser;
  PetscCall(PetscOptionsClear(nullptr));
  PetscCall(PetscOptionsInsertString(nullptr, "-tao_type fire"));
  for (int solve = 0; solve < 300 && !out->converged; ++solve) {
    Relaxer relaxer(*scene.energy, spec);
    PetscCall(relaxer.setup());
    relaxer.set_iteration_hook([&](PetscInt its, Relaxer::HookOutcome *o) -> PetscErrorCode {
      const long n = clock.iterations + its;
      if (n % 200 == 0) out->checked.emplace(n, scene.energy->group_energy(TermGroup::Fiber));
      o->interrupt = its == 70;
      return 0;
    });
    if (keep_clock) relaxer.continue_stage(clock);
    RelaxStats stats;
    PetscCall(relaxer.relax(&stats));
    clock.iterations += stats.iterations;
    if (keep_clock) clock = relaxer.stage_clock();
    out->converged = stats.converged() && !stats.interrupted;
  }
  out->iterations = clock.iterations;
  out->final_energy = scene.energy->group_energy(TermGroup::Fiber);
  PetscCall(PetscOptionsClear(nullptr));
  PetscFunctionReturn(0);
}

TEST(Relaxer, InterruptedStageIsCheckedOnItsOwnCount)
{
  InterruptedStage fresh_clocks;
  ASSERT_EQ(run_interrupted_stage(false, &fresh_clocks), 0);
  EXPECT_FALSE(fresh_clocks.converged) << "each 70-iteration solve alone never reaches a check";

  InterruptedStage stage;
  ASSERT_EQ(run_interrupted_stage(true, &stage), 0);
  ASSERT_TRUE(stage.converged);
  ASSERT_EQ(stage.iterations % 200, 0);
  // Independently: the first multiple of 200 whose E_FB differs from the previous multiple's
  // by < 1e-5 or by a relative 1e-3 (E_FB at 0: the stage's start).
  stage.checked[stage.iterations] = stage.final_energy;
  long expected = -1;
  for (auto it = std::next(stage.checked.begin()); it != stage.checked.end() && expected < 0; ++it) {
    const double previous = std::prev(it)->second, change = std::fabs(it->second - previous);
    if (change < 1e-5 || change / std::fabs(previous) < 1e-3) expected = it->first;
  }
  EXPECT_EQ(stage.iterations, expected);
  EXPECT_GT(stage.iterations, 200) << "the stage must have been checked across interruptions";
}

} // namespace
