// FIRE's vector passes against a plain loop over nodes written from their definitions
// (solve/fire_passes.hpp): the sums in four node lanes bit for bit, the per-node restarts, the
// mixing and the largest step. Node counts that leave a remainder after the groups of four, and
// both blocks. unit.portable_kernels and unit.avx2_kernels run them on the lower levels too.
#include "solve/fire_passes.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <vector>

namespace {

// Values in [-1, 1) from a fixed 64-bit LCG (reproducible on every platform).
std::vector<double> values(std::size_t n, std::uint64_t seed)
{
  std::vector<double> out(n);
  for (double &x : out) {
    seed = seed * 6364136223846793005ULL + 1442695040888963407ULL;
    x = static_cast<double>(seed >> 11) * 0x1p-52 - 1.0;
  }
  return out;
}

// The definition: node k's entries summed in order, node k into partial sum k mod 4.
double node_dot(const double *a, const double *b, int block)
{
  double p = a[0] * b[0];
  for (int j = 1; j < block; ++j) p += a[j] * b[j];
  return p;
}
struct Reference {
  double lanes[4] = {0, 0, 0, 0};
  void add(std::size_t node, double value) { lanes[node % 4] += value; }
  double sum() const { return (lanes[0] + lanes[1]) + (lanes[2] + lanes[3]); }
};

struct Case {
  int block;
  std::size_t nodes;
};
const Case kCases[] = {{3, 0}, {3, 3}, {3, 4}, {3, 37}, {3, 1002}, {1, 1}, {1, 41}};

TEST(FirePasses, GradientSumsAreTheFourLaneSumsOfTheNodes)
{
  for (const Case c : kCases) {
    const std::size_t n = c.nodes * c.block;
    const std::vector<double> g = values(n, 1 + n), v = values(n, 2 + n);
    Reference gv, gg;
    std::size_t uphill = 0;
    for (std::size_t k = 0; k < c.nodes; ++k) {
      const double p = node_dot(&g[k * c.block], &v[k * c.block], c.block);
      gv.add(k, p);
      gg.add(k, node_dot(&g[k * c.block], &g[k * c.block], c.block));
      uphill += p > 0;
    }
    const sf::GradientSums sums = sf::gradient_sums(g.data(), v.data(), n, c.block);
    EXPECT_EQ(sums.gv, gv.sum()) << c.block << " x " << c.nodes;
    EXPECT_EQ(sums.gg, gg.sum()) << c.block << " x " << c.nodes;
    EXPECT_EQ(sums.uphill, uphill) << c.block << " x " << c.nodes;
    if (c.nodes > 30) EXPECT_GT(uphill, c.nodes / 4) << "the data should have nodes on both sides";
  }
}

TEST(FirePasses, VelocityPassRestartsTheUphillNodes)
{
  const double dt = 0.0123;
  for (const Case c : kCases)
    for (const bool uphill : {false, true})
      for (const bool local : {false, true}) {
        const std::size_t n = c.nodes * c.block;
        const std::vector<double> g = values(n, 3 + n), v0 = values(n, 4 + n);
        std::vector<double> v = v0, dx(n, 7.0), v_ref = v0, dx_ref(n);
        Reference vv;
        std::size_t alone_ref = 0;
        for (std::size_t k = 0; k < c.nodes; ++k) {
          const std::size_t i = k * c.block;
          const bool restart = uphill || (local && node_dot(&g[i], &v0[i], c.block) > 0);
          alone_ref += restart && !uphill;
          for (int j = 0; j < c.block; ++j) {
            dx_ref[i + j] = restart ? -0.5 * dt * v0[i + j] : 0.0;
            v_ref[i + j] = (restart ? 0.0 : v0[i + j]) - dt * g[i + j];
          }
          vv.add(k, node_dot(&v_ref[i], &v_ref[i], c.block));
        }
        std::size_t alone = 5; // the pass adds to it
        const double sum = sf::velocity_pass(g.data(), v.data(), dx.data(), n, c.block, dt, uphill, local, &alone);
        EXPECT_EQ(sum, vv.sum()) << c.block << " x " << c.nodes;
        EXPECT_EQ(alone, 5 + alone_ref) << c.block << " x " << c.nodes;
        EXPECT_EQ(v, v_ref) << c.block << " x " << c.nodes;
        EXPECT_EQ(dx, dx_ref) << c.block << " x " << c.nodes;
        if (local && !uphill && c.nodes > 30) EXPECT_GT(alone_ref, c.nodes / 4);
      }
}

TEST(FirePasses, MixingPassStepsAndFindsTheLargestNodeStep)
{
  const double dt = 0.02, alpha = 0.1, mix = 0.37;
  for (const Case c : kCases) {
    const std::size_t n = c.nodes * c.block;
    const std::vector<double> g = values(n, 5 + n), v0 = values(n, 6 + n), dx0 = values(n, 7 + n);
    std::vector<double> v = v0, dx = dx0, v_ref = v0, dx_ref = dx0;
    double largest = 0;
    for (std::size_t k = 0; k < c.nodes; ++k) {
      const std::size_t i = k * c.block;
      for (int j = 0; j < c.block; ++j) {
        v_ref[i + j] = (1.0 - alpha) * v0[i + j] - mix * g[i + j];
        dx_ref[i + j] = dx0[i + j] + dt * v_ref[i + j];
      }
      largest = std::max(largest, node_dot(&dx_ref[i], &dx_ref[i], c.block));
    }
    EXPECT_EQ(sf::mixing_pass(g.data(), v.data(), dx.data(), n, c.block, dt, alpha, mix), largest) << c.block << " x " << c.nodes;
    EXPECT_EQ(v, v_ref) << c.block << " x " << c.nodes;
    EXPECT_EQ(dx, dx_ref) << c.block << " x " << c.nodes;
  }
}

} // namespace
