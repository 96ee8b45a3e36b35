// The vectorised spring and bending kernels (energy/fiber_kernels.hpp) against the one-pass
// scalar loops they replace, written out here: the gradient must be bit-identical (the same
// additions in the same order at every node) and the energy equal to a few ulps (summed in
// vector-lane order), across the periodic boundaries in x and y (and z for a periodic cube),
// on the instruction set this process runs (ctest runs the suite again with
// SPHEROFIBER_KERNELS=portable).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "core/kernel_isa.hpp"
#include "core/rng.hpp"
#include "energy/bend_term.hpp"
#include "energy/spring_term.hpp"

namespace {

using namespace sf;

// Random nodes in the box (wrapped into [-L/2, L/2) in x and y, and z when periodic) and
// elements joining nearby nodes, so that many cross a periodic boundary.
struct Elements {
  std::vector<double> x;
  std::vector<std::array<int, 2>> springs;
  std::vector<std::array<int, 3>> triplets;
  std::vector<double> rest;
};

Elements random_elements(const Box &box, int nodes, std::uint64_t seed)
{
  Rng rng(seed, 5);
  Elements el;
  for (int n = 0; n < nodes; ++n)
    for (int c = 0; c < 3; ++c) el.x.push_back(rng.uniform(-0.5 * box.L, 0.5 * box.L));
  auto near = [&](int n) { // a node within one wrap of n: displace n's copy and wrap it back
    int m = static_cast<int>(rng.uniform() * nodes);
    for (int c = 0; c < 3; ++c) {
      double v = el.x[3 * n + c] + rng.uniform(-1.5, 1.5);
      if (c < 2 || box.periodic_z) v -= box.L * std::round(v / box.L);
      el.x[3 * m + c] = v;
    }
    return m;
  };
  for (int e = 0; e < 4 * nodes; ++e) {
    const int i = static_cast<int>(rng.uniform() * nodes), j = near(i), k = near(j);
    if (i == j || j == k || i == k) continue;
    el.springs.push_back({i, j});
    el.rest.push_back(rng.uniform(0.5, 2.0));
    el.triplets.push_back({i, j, k});
  }
  return el;
}

// The one-pass loops the kernels replace (the terms' energy_gradient before vectorisation).
double scalar_springs(const Box &box, const Elements &el, double k, double *g)
{
  double e = 0;
  for (std::size_t b = 0; b < el.springs.size(); ++b) {
    const int i = el.springs[b][0], j = el.springs[b][1];
    const Vec3 d = box.delta(load(el.x.data(), i), load(el.x.data(), j));
    const double l = std::sqrt(dot(d, d));
    const double s = l - el.rest[b];
    e += s * s;
    const Vec3 f = (k * s / l) * d;
    add_to(g, j, f);
    add_to(g, i, -f);
  }
  return 0.5 * k * e;
}

double scalar_bends(const Box &box, const Elements &el, double k, double *g)
{
  double e = 0;
  for (const auto &t : el.triplets) {
    const Vec3 xj = load(el.x.data(), t[1]);
    const Vec3 a = box.delta(xj, load(el.x.data(), t[0])), b = box.delta(xj, load(el.x.data(), t[2]));
    const double aa = dot(a, a), bb = dot(b, b), ab = dot(a, b);
    const double inv = 1.0 / std::sqrt(aa * bb);
    const double s = 1.0 + ab * inv;
    e += s * s;
    const double q = k * s * inv, inv2 = inv * inv;
    const Vec3 ga = q * (b - (ab * bb * inv2) * a);
    const Vec3 gb = q * (a - (ab * aa * inv2) * b);
    add_to(g, t[0], ga);
    add_to(g, t[2], gb);
    add_to(g, t[1], -(ga + gb));
  }
  return 0.5 * k * e;
}

void expect_same(const Box &box, std::uint64_t seed)
{
  const Elements el = random_elements(box, 500, seed);
  ASSERT_GT(el.springs.size(), 1000u);
  const std::size_t n = el.x.size();
  // Both start from the same non-zero gradient: the terms add to what is there.
  std::vector<double> start(n);
  Rng rng(seed, 6);
  for (double &v : start) v = rng.uniform(-1, 1);
  std::vector<double> g_ref = start, g = start;
  const double ks = 10.0, kb = 0.001;
  const double e_ref = scalar_springs(box, el, ks, g_ref.data()) + scalar_bends(box, el, kb, g_ref.data());
  const SpringTerm springs("FiberStretch", TermGroup::Fiber, el.springs, ks, el.rest);
  const BendTerm bends(el.triplets, kb);
  const double e = springs.energy_gradient(box, el.x.data(), g.data()) + bends.energy_gradient(box, el.x.data(), g.data());
  for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(std::memcmp(&g[i], &g_ref[i], sizeof(double)), 0) << "entry " << i << ": " << g[i] << " vs " << g_ref[i];
  EXPECT_NEAR(e, e_ref, 1e-14 * e_ref);
  // The terms' own energy() is the scalar sum: it agrees as closely.
  EXPECT_NEAR(springs.energy(box, el.x.data()) + bends.energy(box, el.x.data()), e, 1e-14 * e_ref);
}

TEST(FiberKernels, GradientIsBitIdenticalToTheScalarLoopInASlab)
{
  Box box;
  box.L = 8.0;
  for (std::uint64_t seed : {1, 2, 3}) expect_same(box, seed);
}

TEST(FiberKernels, GradientIsBitIdenticalToTheScalarLoopInAPeriodicCube)
{
  Box box;
  box.L = 8.0;
  box.periodic_z = true;
  for (std::uint64_t seed : {4, 5}) expect_same(box, seed);
}

TEST(FiberKernels, RunsOnTheRequestedInstructionSet)
{
  const char *forced = std::getenv("SPHEROFIBER_KERNELS");
  if (forced && std::strcmp(forced, "portable") == 0)
    EXPECT_EQ(kernel_isa(), KernelIsa::Portable);
  else
    EXPECT_EQ(kernel_isa(), __builtin_cpu_supports("avx2") ? KernelIsa::Avx2 : KernelIsa::Portable);
  std::printf("kernels: %s\n", kernel_isa_name(kernel_isa()));
}

} // namespace
