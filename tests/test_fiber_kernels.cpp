// The vectorised spring and bending kernels (energy/fiber_kernels.hpp) against the one-pass
// scalar loops they replace, written out here: the gradient must be bit-identical (the same
// additions in the same order at every node) and the energy equal to a few ulps (summed in
// vector-lane order), across the periodic boundaries in x and y (and z for a periodic cube),
// on the instruction set this process runs (ctest runs the suite again with
// SPHEROFIBER_KERNELS=portable). Then the fused fiber pass (energy/fiber_pass.hpp) against those
// kernels: the same energy and gradient to rounding (it adds in another order); and its energy
// against its eight-lane definition, bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "core/kernel_isa.hpp"
#include "core/rng.hpp"
#include "core/error.hpp"
#include "energy/fiber_pass.hpp"
#include "energy/fiber_term.hpp"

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

// Random fibers: chains of nearby nodes (many bonds cross a periodic boundary), each bond
// pointing either way along its chain, a triplet at every inner node of a chain.
Elements random_fibers(const Box &box, int chains, int length, std::uint64_t seed)
{
  Rng rng(seed, 7);
  Elements el;
  for (int c = 0; c < chains; ++c) {
    Vec3 r{rng.uniform(-0.5 * box.L, 0.5 * box.L), rng.uniform(-0.5 * box.L, 0.5 * box.L), rng.uniform(-0.4 * box.L, 0.4 * box.L)};
    for (int k = 0; k < length; ++k) {
      const int node = static_cast<int>(el.x.size() / 3);
      auto wrapped = [&](double v) { return v - box.L * std::round(v / box.L); };
      el.x.insert(el.x.end(), {wrapped(r.x), wrapped(r.y), box.periodic_z ? wrapped(r.z) : r.z});
      if (k > 0) {
        el.springs.push_back(rng.uniform() < 0.5 ? std::array<int, 2>{node - 1, node} : std::array<int, 2>{node, node - 1});
        el.rest.push_back(rng.uniform(0.8, 1.2));
      }
      if (k > 1) el.triplets.push_back({node - 2, node - 1, node});
      r = r + Vec3{rng.uniform(0.5, 1.0), rng.uniform(-0.4, 0.4), rng.uniform(-0.4, 0.4)};
    }
  }
  return el;
}

// Closed fibers: rings of 8 nodes along x around the periodic box (L = 8), jittered so that they
// bend, each bond pointing either way, a triplet at every node (the fused pass's closing triplets).
void add_rings(const Box &box, int rings, std::uint64_t seed, Elements &el)
{
  Rng rng(seed, 9);
  const int per_ring = static_cast<int>(box.L);
  for (int r = 0; r < rings; ++r) {
    const int first = static_cast<int>(el.x.size() / 3);
    const double y = rng.uniform(-0.5 * box.L, 0.5 * box.L), z = rng.uniform(-0.4 * box.L, 0.4 * box.L);
    for (int k = 0; k < per_ring; ++k)
      el.x.insert(el.x.end(), {-0.5 * box.L + k + rng.uniform(0.0, 0.3), y + rng.uniform(-0.2, 0.2), z + rng.uniform(-0.2, 0.2)});
    for (int k = 0; k < per_ring; ++k) {
      const int a = first + k, b = first + (k + 1) % per_ring;
      el.springs.push_back(rng.uniform() < 0.5 ? std::array<int, 2>{a, b} : std::array<int, 2>{b, a});
      el.rest.push_back(1.0);
      el.triplets.push_back({first + (k + per_ring - 1) % per_ring, a, b});
    }
  }
}

void expect_fused_matches_parts(const Box &box, std::uint64_t seed)
{
  Elements el = random_fibers(box, 60, 12, seed);
  add_rings(box, 5, seed, el);
  const double ks = 10.0, kb = 0.3;
  // One rest length for the fused term; the parts get the same.
  el.rest.assign(el.springs.size(), 0.97);
  const std::size_t n = el.x.size();
  std::vector<double> start(n);
  Rng rng(seed, 8);
  for (double &v : start) v = rng.uniform(-1, 1);
  std::vector<double> g_parts = start, g_fused = start;
  const SpringTerm springs("FiberStretch", TermGroup::Fiber, el.springs, ks, el.rest);
  const BendTerm bends(el.triplets, kb);
  const double e_parts = springs.energy_gradient(box, el.x.data(), g_parts.data()) + bends.energy_gradient(box, el.x.data(), g_parts.data());
  const FiberTerm fiber(el.springs, el.triplets, ks, 0.97, kb);
  const double e_fused = fiber.energy_gradient(box, el.x.data(), g_fused.data());
  double scale = 0, worst = 0;
  for (std::size_t i = 0; i < n; ++i) {
    scale = std::max(scale, std::fabs(g_parts[i] - start[i]));
    worst = std::max(worst, std::fabs(g_fused[i] - g_parts[i]));
  }
  ASSERT_GT(scale, 1.0) << "the configuration must be strained";
  EXPECT_LT(worst, 1e-14 * scale);
  EXPECT_NEAR(e_fused, e_parts, 1e-14 * e_parts);
  EXPECT_NEAR(fiber.energy(box, el.x.data()), e_parts, 1e-14 * e_parts);
  std::vector<PartEnergy> parts;
  fiber.part_energies(box, el.x.data(), parts);
  ASSERT_EQ(parts.size(), 2u);
  EXPECT_EQ(parts[0].name, "FiberStretch");
  EXPECT_EQ(parts[0].energy, springs.energy(box, el.x.data()));
  EXPECT_EQ(parts[1].name, "FiberBend");
  EXPECT_EQ(parts[1].energy, bends.energy(box, el.x.data()));
}

TEST(FiberKernels, FusedPassMatchesTheSeparateTermsInASlab)
{
  Box box;
  box.L = 8.0;
  for (std::uint64_t seed : {1, 2}) expect_fused_matches_parts(box, seed);
}

TEST(FiberKernels, FusedPassMatchesTheSeparateTermsInAPeriodicCube)
{
  Box box;
  box.L = 8.0;
  box.periodic_z = true;
  for (std::uint64_t seed : {3, 4}) expect_fused_matches_parts(box, seed);
}

// The fused pass lays the bonds out fiber by fiber and sums their energies, and those of the
// neighbouring-bond triplets, in eight fixed lanes (element k into lane k mod 8,
// energy/lane_sum.hpp) whatever the vector width, then adds the closed fibers' closing triplets:
// so its energy is this loop's bit for bit on every instruction set (ctest runs it again on the
// AVX2 and portable levels). The loop takes the layout from the topology and checks it: each bond
// once, oriented along its fiber, and every triplet once.
TEST(FiberKernels, FusedEnergyIsTheEightLaneSumOnEveryInstructionSet)
{
  for (const bool periodic_z : {false, true}) {
    Box box;
    box.L = 8.0;
    box.periodic_z = periodic_z;
    Elements el = random_fibers(box, 60, 12, 9);
    add_rings(box, 5, 10, el);
    const double ks = 10.0, kb = 0.3, rest = 0.97;
    const FiberTopology t(el.springs, el.triplets);
    ASSERT_EQ(t.num_bonds(), el.springs.size());
    ASSERT_EQ(t.num_triplets(), el.triplets.size());
    ASSERT_EQ(t.closing_last.size(), 5u);
    std::vector<int> seen(el.springs.size(), 0);
    auto x = [&](int node) { return load(el.x.data(), node); };
    // (1 + cos theta)^2 of the triplet where bond p ends and bond q starts.
    auto bend = [&](int p, int q) {
      EXPECT_EQ(t.to[p], t.from[q]);
      const Vec3 a = box.delta(x(t.to[p]), x(t.from[p])), b = box.delta(x(t.from[q]), x(t.to[q]));
      const double s = 1.0 + dot(a, b) * (1.0 / std::sqrt(dot(a, a) * dot(b, b)));
      return s * s;
    };
    double stretch[8] = {}, bends[8] = {};
    for (std::size_t k = 0; k < t.num_bonds(); ++k) {
      const auto &bond = el.springs[t.bond_of[k]];
      ++seen[t.bond_of[k]];
      EXPECT_TRUE((t.from[k] == bond[0] && t.to[k] == bond[1]) || (t.from[k] == bond[1] && t.to[k] == bond[0]));
      const Vec3 d = box.delta(x(t.from[k]), x(t.to[k]));
      const double s = std::sqrt(dot(d, d)) - rest;
      stretch[k % 8] += s * s;
      if (k + 1 < t.num_bonds() && t.linked[k] != 0.0) bends[k % 8] += bend(k, k + 1);
    }
    EXPECT_EQ(seen, std::vector<int>(el.springs.size(), 1));
    auto lanes = [](const double *l) { return ((l[0] + l[1]) + (l[2] + l[3])) + ((l[4] + l[5]) + (l[6] + l[7])); };
    double bend_sum = lanes(bends);
    for (std::size_t c = 0; c < t.closing_last.size(); ++c) bend_sum += bend(t.closing_last[c], t.closing_first[c]);
    const double expected = 0.5 * ks * lanes(stretch) + 0.5 * kb * bend_sum;
    const FiberTerm fiber(el.springs, el.triplets, ks, rest, kb);
    std::vector<double> g(el.x.size(), 0.0);
    ASSERT_GT(el.springs.size(), 500u);
    EXPECT_EQ(fiber.energy_gradient(box, el.x.data(), g.data()), expected) << kernel_isa_name(kernel_isa());
  }
}

TEST(FiberKernels, FusedTermRefusesTripletsThatAreNotBondPairs)
{
  const std::vector<std::array<int, 2>> bonds{{0, 1}, {1, 2}, {2, 3}};
  EXPECT_NO_THROW(FiberTerm(bonds, {{0, 1, 2}, {3, 2, 1}}, 1.0, 1.0, 1.0));
  EXPECT_THROW(FiberTerm(bonds, {{0, 1, 3}}, 1.0, 1.0, 1.0), InputError) << "no bond 1-3";
  EXPECT_THROW(FiberTerm(bonds, {{0, 1, 2}, {0, 1, 2}}, 1.0, 1.0, 1.0), InputError) << "bond 0-1 an arm of two triplets at node 1";
}

TEST(FiberKernels, RunsOnTheRequestedInstructionSet)
{
  const bool avx512 = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512vl");
  const KernelIsa cpu = avx512 ? KernelIsa::Avx512 : __builtin_cpu_supports("avx2") ? KernelIsa::Avx2 : KernelIsa::Portable;
  const char *forced = std::getenv("SPHEROFIBER_KERNELS");
  if (forced && std::strcmp(forced, "portable") == 0)
    EXPECT_EQ(kernel_isa(), KernelIsa::Portable);
  else if (forced && std::strcmp(forced, "avx2") == 0)
    EXPECT_EQ(kernel_isa(), cpu == KernelIsa::Portable ? cpu : KernelIsa::Avx2);
  else
    EXPECT_EQ(kernel_isa(), cpu);
  std::printf("kernels: %s\n", kernel_isa_name(kernel_isa()));
}

} // namespace
