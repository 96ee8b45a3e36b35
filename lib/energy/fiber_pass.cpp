// Compiled with -fno-trapping-math and -fopenmp-simd (CMakeLists.txt), as fiber_kernels.cpp: the
// minimum-image selects if-convert and the element loops vectorise; values are unchanged by either.
#include "energy/fiber_pass.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <unordered_map>

#include "core/error.hpp"
#include "core/image_wrap.hpp"
#include "core/kernel_isa.hpp"
#include "energy/lane_sum.hpp"

namespace sf {

namespace {
std::uint64_t pair_key(int a, int b)
{
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(std::min(a, b))) << 32) | static_cast<std::uint32_t>(std::max(a, b));
}
std::string triplet_text(const std::array<int, 3> &t)
{
  return "(" + std::to_string(t[0]) + ", " + std::to_string(t[1]) + ", " + std::to_string(t[2]) + ")";
}
} // namespace

FiberTopology::FiberTopology(const std::vector<std::array<int, 2>> &bonds, const std::vector<std::array<int, 3>> &triplets)
{
  const int nb = static_cast<int>(bonds.size()), nt = static_cast<int>(triplets.size());
  std::unordered_map<std::uint64_t, int> bond_of;
  int nodes = 0;
  for (int b = 0; b < nb; ++b) {
    from.push_back(bonds[b][0]);
    to.push_back(bonds[b][1]);
    bond_of.emplace(pair_key(bonds[b][0], bonds[b][1]), b); // a repeated pair: the first (same vector)
    nodes = std::max({nodes, bonds[b][0] + 1, bonds[b][1] + 1});
  }
  at_from.assign(nb, 2 * nt);
  at_to.assign(nb, 2 * nt);
  // The arm from the centre j to the end node: +d_b if the bond points from j, -d_b otherwise;
  // its gradient slot goes to the bond's end at j.
  auto arm = [&](const std::array<int, 3> &t, int end, int slot, double *sign) {
    const auto found = bond_of.find(pair_key(t[1], end));
    if (found == bond_of.end()) throw InputError("fiber term: bending triplet " + triplet_text(t) + " has no bond " + std::to_string(t[1]) + "-" + std::to_string(end));
    const int b = found->second;
    *sign = from[b] == t[1] ? 1.0 : -1.0;
    int &at = from[b] == t[1] ? at_from[b] : at_to[b];
    if (at != 2 * nt) throw InputError("fiber term: bond " + std::to_string(b) + " is an arm of two bending triplets at node " + std::to_string(t[1]));
    at = slot;
    return b;
  };
  for (int m = 0; m < nt; ++m) {
    double sa, sb;
    arm_a.push_back(arm(triplets[m], triplets[m][0], m, &sa));
    arm_b.push_back(arm(triplets[m], triplets[m][2], nt + m, &sb));
    orientation.push_back(sa * sb);
  }
  std::vector<std::vector<int>> incident(nodes);
  for (int b = 0; b < nb; ++b) {
    incident[from[b]].push_back(b);
    incident[to[b]].push_back(b);
  }
  node_first.push_back(0);
  for (int n = 0; n < nodes; ++n) {
    if (incident[n].empty()) continue;
    node_id.push_back(n);
    for (int b : incident[n]) {
      node_bond.push_back(b);
      node_sign.push_back(to[b] == n ? 1.0 : -1.0); // a bond from n to n (none in a network) would cancel
    }
    node_first.push_back(static_cast<int>(node_bond.size()));
  }
}

FiberScratch::FiberScratch(const FiberTopology &t)
{
  for (auto &c : d) c.resize(t.num_bonds());
  for (auto &c : force) c.resize(t.num_bonds());
  for (auto &c : arm_gradient) c.assign(2 * t.num_triplets() + 1, 0.0); // the last slot stays 0
  length_squared.resize(t.num_bonds());
}

namespace {

struct PassArgs {
  ImageWrap w;
  const double *x;
  const FiberTopology *t;
  const double *rest;
  double ks, kb;
  FiberScratch *s;
};

// Each bond's and each triplet's arithmetic is the separate kernels' (energy/fiber_kernels.cpp),
// operation for operation: only the order in which the nodes sum the contributions differs. So
// a straight lattice fiber bends exactly zero, as there.
[[gnu::always_inline]] inline double bond_body(const PassArgs a)
{
  const int *from = a.t->from.data(), *to = a.t->to.data();
  const double *x = a.x, *rest = a.rest;
  double *dx_ = a.s->d[0].data(), *dy_ = a.s->d[1].data(), *dz_ = a.s->d[2].data(), *l2_ = a.s->length_squared.data();
  double *fx_ = a.s->force[0].data(), *fy_ = a.s->force[1].data(), *fz_ = a.s->force[2].data();
  const ImageWrap w = a.w;
  const double ks = a.ks;
  return lane_sum(a.t->num_bonds(), [=](std::size_t b) {
    const int i = from[b], j = to[b];
    const double dx = w.x(x[3 * j] - x[3 * i]), dy = w.y(x[3 * j + 1] - x[3 * i + 1]), dz = w.z(x[3 * j + 2] - x[3 * i + 2]);
    const double l2 = dx * dx + dy * dy + dz * dz, l = std::sqrt(l2);
    const double s = l - rest[b], c = ks * s / l;
    dx_[b] = dx;
    dy_[b] = dy;
    dz_[b] = dz;
    l2_[b] = l2;
    fx_[b] = c * dx;
    fy_[b] = c * dy;
    fz_[b] = c * dz;
    return s * s;
  });
}

[[gnu::always_inline]] inline double triplet_body(const PassArgs a)
{
  const int *ba = a.t->arm_a.data(), *bb = a.t->arm_b.data();
  const double *sigma = a.t->orientation.data();
  const double *dx = a.s->d[0].data(), *dy = a.s->d[1].data(), *dz = a.s->d[2].data(), *l2 = a.s->length_squared.data();
  double *gx = a.s->arm_gradient[0].data(), *gy = a.s->arm_gradient[1].data(), *gz = a.s->arm_gradient[2].data();
  const double kb = a.kb;
  const std::size_t n = a.t->num_triplets();
  return lane_sum(n, [=](std::size_t m) {
    const int p = ba[m], q = bb[m];
    const double sg = sigma[m], aa = l2[p], bb2 = l2[q];
    const double ax = dx[p], ay = dy[p], az = dz[p], bx = dx[q], by = dy[q], bz = dz[q];
    // The arms are +-d_a and +-d_b; with sigma the product of their signs, a.b = sigma d_a.d_b and
    // the arm gradients q (b - c_a a), q (a - c_b b) are, in the bonds' own directions,
    // q (sigma d_b - c_a d_a) and q (sigma d_a - c_b d_b) (sign flips are exact).
    const double ab = sg * (ax * bx + ay * by + az * bz);
    const double inv = 1.0 / std::sqrt(aa * bb2);
    const double s = 1.0 + ab * inv;
    const double f = kb * s * inv, inv2 = inv * inv;
    const double ca = ab * bb2 * inv2, cb = ab * aa * inv2;
    gx[m] = f * (sg * bx - ca * ax);
    gy[m] = f * (sg * by - ca * ay);
    gz[m] = f * (sg * bz - ca * az);
    gx[n + m] = f * (sg * ax - cb * bx);
    gy[n + m] = f * (sg * ay - cb * by);
    gz[n + m] = f * (sg * az - cb * bz);
    return s * s;
  });
}

[[gnu::always_inline]] inline void bond_total_body(const PassArgs a)
{
  const int *u = a.t->at_from.data(), *v = a.t->at_to.data();
  const std::size_t n = a.t->num_bonds();
  for (int c = 0; c < 3; ++c) {
    double *f = a.s->force[c].data();
    const double *g = a.s->arm_gradient[c].data();
#pragma omp simd
    for (std::size_t b = 0; b < n; ++b) f[b] += g[u[b]] + g[v[b]];
  }
}

// Scalar: a node has at most a few bonds, and its three sums go to g once.
[[gnu::always_inline]] inline void node_body(const PassArgs a, double *g)
{
  const FiberTopology &t = *a.t;
  const double *fx = a.s->force[0].data(), *fy = a.s->force[1].data(), *fz = a.s->force[2].data();
  for (std::size_t k = 0; k < t.node_id.size(); ++k) {
    double sx = 0, sy = 0, sz = 0;
    for (int e = t.node_first[k]; e < t.node_first[k + 1]; ++e) {
      const int b = t.node_bond[e];
      const double sign = t.node_sign[e];
      sx += sign * fx[b];
      sy += sign * fy[b];
      sz += sign * fz[b];
    }
    double *gn = g + 3 * t.node_id[k];
    gn[0] += sx;
    gn[1] += sy;
    gn[2] += sz;
  }
}

[[gnu::always_inline]] inline FiberSums fiber_body(const PassArgs a, double *g)
{
  FiberSums sums{bond_body(a), triplet_body(a)};
  bond_total_body(a);
  node_body(a, g);
  return sums;
}

[[gnu::target("avx512f,avx512dq,avx512vl,prefer-vector-width=512")]] FiberSums fiber_avx512(const PassArgs a, double *g) { return fiber_body(a, g); }
[[gnu::target("avx2")]] FiberSums fiber_avx2(const PassArgs a, double *g) { return fiber_body(a, g); }
FiberSums fiber_portable(const PassArgs a, double *g) { return fiber_body(a, g); }

} // namespace

FiberSums fiber_pass(const Box &box, const double *x, const FiberTopology &t, const double *rest, double ks, double kb,
                     FiberScratch &s, double *g)
{
  const PassArgs a{ImageWrap(box), x, &t, rest, ks, kb, &s};
  switch (kernel_isa()) {
  case KernelIsa::Avx512: return fiber_avx512(a, g);
  case KernelIsa::Avx2: return fiber_avx2(a, g);
  case KernelIsa::Portable: break;
  }
  return fiber_portable(a, g);
}

} // namespace sf
