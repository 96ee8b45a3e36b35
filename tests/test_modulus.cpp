// Observables: numpy.gradient-compatible derivative, the apparent shear modulus and the fiber
// observables (stress, tension, non-affinity) on hand-checkable configurations.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

#include "observe/fiber_observables.hpp"
#include "observe/modulus.hpp"
#include "scene/fiber_scene.hpp"

namespace {

using namespace sf;

double quad(double x) { return 3 * x * x + 2 * x + 1; } // y' = 6x + 2

TEST(Modulus, NumpyGradientUniformGrid)
{
  const std::vector<double> x = {0.0, 0.5, 1.0, 1.5, 2.0};
  const std::vector<double> y = {1.0, 2.75, 6.0, 10.75, 17.0}; // 3x^2 + 2x + 1, by hand
  for (std::size_t i = 0; i < x.size(); ++i) ASSERT_EQ(y[i], quad(x[i]));
  const std::vector<double> d = numpy_gradient(y, x);
  ASSERT_EQ(d.size(), x.size());
  // Interior: the centred second-order formula is exact for a quadratic: 6x + 2.
  EXPECT_NEAR(d[1], 5.0, 1e-12);
  EXPECT_NEAR(d[2], 8.0, 1e-12);
  EXPECT_NEAR(d[3], 11.0, 1e-12);
  // Ends: first-order one-sided differences (edge_order = 1).
  EXPECT_NEAR(d[0], (2.75 - 1.0) / 0.5, 1e-12); // 3.5
  EXPECT_NEAR(d[4], (17.0 - 10.75) / 0.5, 1e-12); // 12.5
  EXPECT_NEAR(d[0], 3.5, 1e-12);
  EXPECT_NEAR(d[4], 12.5, 1e-12);
}

TEST(Modulus, NumpyGradientNonUniformGrid)
{
  const std::vector<double> x = {0.0, 0.1, 0.4, 1.0, 1.2, 2.0};
  std::vector<double> y;
  for (double xi : x) y.push_back(quad(xi)); // 1, 1.23, 2.28, 6, 7.72, 17
  const std::vector<double> d = numpy_gradient(y, x);
  ASSERT_EQ(d.size(), x.size());
  for (std::size_t i = 1; i + 1 < x.size(); ++i) EXPECT_NEAR(d[i], 6 * x[i] + 2, 1e-12) << "x = " << x[i];
  // Ends by hand: (1.23 - 1)/0.1 = 2.3 and (17 - 7.72)/0.8 = 11.6; for a quadratic the one-sided
  // slope is the derivative at the midpoint, 3 (x0 + x1) + 2: 2.3 and 3 * 3.2 + 2 = 11.6.
  EXPECT_NEAR(d[0], 2.3, 1e-12);
  EXPECT_NEAR(d[5], 11.6, 1e-12);
}

TEST(Modulus, NumpyGradientDegenerateInputs)
{
  const std::vector<double> two = numpy_gradient({1.0, 4.0}, {0.0, 2.0});
  ASSERT_EQ(two.size(), 2u);
  EXPECT_EQ(two[0], 1.5);
  EXPECT_EQ(two[1], 1.5);
  const std::vector<double> one = numpy_gradient({1.0}, {0.0});
  ASSERT_EQ(one.size(), 1u);
  EXPECT_TRUE(std::isnan(one[0]));
}

TEST(Modulus, ApparentModulusOfQuadraticEnergy)
{
  // E = a gamma^2: dE/dgamma = 2 a gamma, exactly reproduced inside by the centred formula (even
  // on the slightly non-uniform grid that i * 0.005 gives in floating point), so
  // G = 2 a gamma / (V gamma) = 2a / V. At gamma = 0, G is undefined (NaN). At the last point the
  // derivative is the backward difference (E_n - E_{n-1}) / dgamma = a (gamma_n + gamma_{n-1}).
  const double a = 5.0, V = 27000.0;
  std::vector<double> gamma, e;
  for (int i = 0; i <= 10; ++i) {
    gamma.push_back(0.005 * i);
    e.push_back(a * gamma.back() * gamma.back());
  }
  const std::vector<double> G = apparent_modulus(gamma, e, V);
  ASSERT_EQ(G.size(), gamma.size());
  EXPECT_TRUE(std::isnan(G[0]));
  for (std::size_t i = 1; i + 1 < G.size(); ++i) EXPECT_NEAR(G[i], 2 * a / V, 1e-12 * (2 * a / V)) << "gamma " << gamma[i];
  const std::size_t n = G.size() - 1;
  const double last = ((e[n] - e[n - 1]) / (gamma[n] - gamma[n - 1])) / (V * gamma[n]);
  EXPECT_NEAR(G[n], last, 1e-12 * last);
  EXPECT_NEAR(G[n], a * (0.05 + 0.045) / (V * 0.05), 1e-12 * last); // = 3.5185e-4 vs 2a/V = 3.7037e-4
}


TEST(FiberObservables, SingleBondStress)
{
  // One bond of rest length l0 = 2 sqrt 2 stretched to l = l0 + d in an otherwise empty network
  // (default box, V_norm = H^3 = 27000): tension T = ks d, virial sum T l = ks d (l0 + d), so
  // sigma = -ks d (l0 + d) / V_norm (negative = contractile for a stretched bond), E = ks d^2/2.
  const double ks = 10.0, l0 = 2.0 * std::numbers::sqrt2, V = 27000.0;
  for (const double d : {0.25, -0.1}) {
    for (const bool wrap : {false, true}) {
      // Unit bond directions (2, +-3, 6)/7; the second placement crosses x = 16 and y = -16.
      const Vec3 x0 = wrap ? Vec3{15.5, -15.5, 3.0} : Vec3{0.5, 1.0, -2.0};
      const Vec3 u = (1.0 / 7.0) * Vec3{2, wrap ? -3.0 : 3.0, 6};
      FiberNetwork net;
      Vec3 x1 = x0 + (l0 + d) * u;
      EXPECT_EQ(wrap, x1.x > 16 && x1.y < -16);
      if (x1.x > 16) x1.x -= 32;
      if (x1.y < -16) x1.y += 32;
      net.position = {x0, x1};
      net.fixed = {0, 0};
      net.cavity_boundary = {0, 0};
      net.bonds = {{0, 1}};
      const FiberScene scene = make_fiber_scene(net, ks, 0.001);
      ASSERT_EQ(scene.network.box.norm_volume(), V);
      const std::vector<double> x = scene.reference_positions();
      const FiberObservables o = measure_fiber(scene, x, x, 0.0);
      EXPECT_NEAR(o.sigma, -ks * d * (l0 + d) / V, 1e-15) << "d " << d;
      EXPECT_NEAR(o.tension, ks * d, 1e-12);
      EXPECT_NEAR(o.e_stretch, 0.5 * ks * d * d, 1e-12);
      EXPECT_EQ(o.e_bend, 0.0);
      EXPECT_EQ(o.e_fb, o.e_stretch);
      EXPECT_EQ(o.nonaffinity, 0.0);
      if (d > 0) {
        EXPECT_LT(o.sigma, 0.0);
      } else {
        EXPECT_GT(o.sigma, 0.0);
      }
    }
  }
}

TEST(FiberObservables, NonAffinityOfAffineAndShiftedFields)
{
  const SceneSpec spec;
  const FiberScene scene = build_fiber_scene(spec, 2);
  const std::vector<double> ref = scene.reference_positions();
  ASSERT_GT(scene.energy->layout().num_blocks(), 1000);
  const double gamma = 0.3;
  std::vector<double> affine = ref;
  for (int i = 0; i < scene.network.num_nodes(); ++i) affine[3 * i + 1] = ref[3 * i + 1] + gamma * ref[3 * i + 2];
  // U_NA = mean over free nodes of |dR - gamma z_ref e_y|: zero for the affine field (rounding
  // of y + gamma z - y - gamma z only).
  EXPECT_NEAR(measure_fiber(scene, affine, ref, gamma).nonaffinity, 0.0, 1e-13);
  // A uniform extra displacement u e_x leaves the residual (u, 0, 0) at every free node: |u|.
  for (const double u : {0.37, -0.37, 1.5}) {
    std::vector<double> x = affine;
    for (int i = 0; i < scene.network.num_nodes(); ++i) x[3 * i] += u;
    EXPECT_NEAR(measure_fiber(scene, x, ref, gamma).nonaffinity, std::fabs(u), 1e-13) << "u " << u;
  }
  // Any uniform extra displacement u (here with a z component, which must not enter the affine
  // part gamma z_ref e_y) gives |u| = sqrt(0.2^2 + 0.3^2 + 0.6^2) = 0.7.
  {
    std::vector<double> x = affine;
    for (int i = 0; i < scene.network.num_nodes(); ++i) {
      x[3 * i] += 0.2;
      x[3 * i + 1] -= 0.3;
      x[3 * i + 2] += 0.6;
    }
    EXPECT_NEAR(measure_fiber(scene, x, ref, gamma).nonaffinity, 0.7, 1e-13);
  }
  // Without the shear term the same affine field has U_NA = mean |gamma z_ref| over free nodes.
  double mean_abs_z = 0;
  for (int node : scene.energy->layout().node_of_dof) mean_abs_z += std::fabs(ref[3 * node + 2]);
  mean_abs_z /= scene.energy->layout().num_blocks();
  EXPECT_NEAR(measure_fiber(scene, affine, ref, 0.0).nonaffinity, gamma * mean_abs_z, 1e-12);
}

} // namespace
