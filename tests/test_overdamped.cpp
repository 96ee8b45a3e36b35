// Overdamped forward-Euler dynamics: the discrete solution of a single spring, its O(dt)
// distance to the continuous exponential relaxation, and an energy that never increases on a
// sheared fiber network.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "scene/fiber_scene.hpp"
#include "solve/overdamped.hpp"

namespace {

using namespace sf;

// Node 0 fixed at the origin, node 1 free on the x axis; spring k = 2, rest length 1.
std::unique_ptr<Energy> single_spring(double x1)
{
  std::vector<std::unique_ptr<Term>> terms;
  terms.push_back(std::make_unique<SpringTerm>("Spring", TermGroup::Fiber, std::vector<std::array<int, 2>>{{0, 1}}, 2.0,
                                               std::vector<double>{1.0}));
  return std::make_unique<Energy>(Box{}, std::move(terms), make_dof_layout({1, 0}, {1, 1}),
                                  std::vector<double>{0, 0, 0, x1, 0, 0});
}

TEST(Overdamped, SingleSpringFollowsTheEulerRecursion)
{
  auto energy = single_spring(1.5);
  OverdampedStats stats;
  const OverdampedSpec spec{0.005, 1.0};
  ASSERT_EQ(advance_overdamped(*energy, spec, 1000, &stats), 0);
  // dx/dt = -mu k (x - 1): forward Euler gives x_n - 1 = 0.5 (1 - mu k dt)^n.
  const double discrete = 1.0 + 0.5 * std::pow(1.0 - 2.0 * 0.005, 1000);
  EXPECT_NEAR(energy->positions()[3], discrete, 1e-13);
  // Against the continuous solution 0.5 exp(-k t) at t = n dt = 5: (1 - h)^n = exp(-n h -
  // n h^2 / 2 - n h^3 / 3 ...) with h = k dt, so the deviation ratio is exp(-0.05) up to
  // n h^3 / 3 = 3e-4: forward Euler's first-order error, nothing else.
  const double exact = 1.0 + 0.5 * std::exp(-2.0 * 5.0);
  EXPECT_NEAR((energy->positions()[3] - 1.0) / (exact - 1.0), std::exp(-0.05), 5e-4);
  EXPECT_LE(stats.max_increase, 0.0);
  EXPECT_NEAR(stats.energy_end, (discrete - 1.0) * (discrete - 1.0), 1e-15);
}

// The TS path integrates the same flow with error control: at tight tolerances it lands on
// the continuous solution 1 + 0.5 exp(-k t), explicitly (Runge-Kutta) and with the Jacobian
// -mu H (Rosenbrock-W).
TEST(Overdamped, TimeSteppersMatchTheExponentialRelaxation)
{
  for (const char *options : {"-overdamped_ts_type rk -overdamped_ts_rk_type 5dp", "-overdamped_ts_type rosw"}) {
    ASSERT_EQ(PetscOptionsClear(nullptr), 0);
    ASSERT_EQ(PetscOptionsInsertString(nullptr, options), 0);
    ASSERT_EQ(PetscOptionsInsertString(nullptr, "-overdamped_ts_adapt_type basic -overdamped_ts_rtol 1e-10 -overdamped_ts_atol 1e-10"), 0);
    auto energy = single_spring(1.5);
    OverdampedStats stats;
    OverdampedSpec spec{0.005, 1.0};
    spec.use_ts = true;
    ASSERT_EQ(advance_overdamped(*energy, spec, 1000, &stats), 0) << options; // t = 5
    const double exact = 1.0 + 0.5 * std::exp(-2.0 * 5.0);
    EXPECT_NEAR(energy->positions()[3], exact, 1e-8) << options;
    EXPECT_LE(stats.max_increase, 0.0) << options;
    EXPECT_GT(stats.steps, 0) << options;
    ASSERT_EQ(PetscOptionsClear(nullptr), 0);
  }
}

TEST(Overdamped, EnergyNeverIncreasesOnAShearedNetwork)
{
  SceneSpec spec;
  spec.network.L = 12;
  FiberScene scene = build_fiber_scene(spec, 3);
  apply_boundary_shear(scene.network, 0.05, scene.energy->positions());
  OverdampedStats stats;
  ASSERT_EQ(advance_overdamped(*scene.energy, {0.005, 1.0}, 2000, &stats), 0);
  EXPECT_LT(stats.energy_end, 0.5 * stats.energy_start);
  EXPECT_LE(stats.max_increase, 0.0) << "an overdamped step raised the energy";
}

TEST(Overdamped, RejectsNonPositiveStep)
{
  auto energy = single_spring(1.5);
  OverdampedStats stats;
  EXPECT_THROW((void)advance_overdamped(*energy, {0.0, 1.0}, 1, &stats), InputError);
  EXPECT_THROW((void)advance_overdamped(*energy, {0.005, -1.0}, 1, &stats), InputError);
}

} // namespace
