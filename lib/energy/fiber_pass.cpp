// Compiled with -fno-trapping-math and -fopenmp-simd (CMakeLists.txt), as fiber_kernels.cpp: the
// minimum-image selects if-convert and the element loops vectorise; values are unchanged by either.
#include "energy/fiber_pass.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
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

FiberTopology::FiberTopology(const std::vector<std::array<int, 2>> &bonds, const std::vector<std::array<int, 3>> &triplet_nodes)
{
  const int nb = static_cast<int>(bonds.size()), nt = static_cast<int>(triplet_nodes.size());
  std::unordered_map<std::uint64_t, int> bond_with;
  int nodes = 0;
  for (int b = 0; b < nb; ++b) {
    bond_with.emplace(pair_key(bonds[b][0], bonds[b][1]), b); // a repeated pair: the first (same vector)
    nodes = std::max({nodes, bonds[b][0] + 1, bonds[b][1] + 1});
  }
  // The triplet at each end of each bond (end 0: bonds[b][0], end 1: bonds[b][1]), and each
  // triplet's two bonds.
  std::vector<std::array<int, 2>> triplet_at(nb, {-1, -1});
  std::vector<std::array<int, 2>> arms(nt);
  for (int m = 0; m < nt; ++m) {
    const std::array<int, 3> &t = triplet_nodes[m];
    for (int side = 0; side < 2; ++side) {
      const int end = t[2 * side];
      const auto found = bond_with.find(pair_key(t[1], end));
      if (found == bond_with.end()) throw InputError("fiber term: bending triplet " + triplet_text(t) + " has no bond " + std::to_string(t[1]) + "-" + std::to_string(end));
      const int b = found->second;
      int &at = triplet_at[b][bonds[b][0] == t[1] ? 0 : 1];
      if (at >= 0) throw InputError("fiber term: bond " + std::to_string(b) + " is an arm of two bending triplets at node " + std::to_string(t[1]));
      at = m;
      arms[m][side] = b;
    }
  }
  // Walks a fiber from bond `first`, entered at node `entry`, appending its bonds oriented along
  // it; returns the bond it would continue with (-1 at an open end).
  std::vector<char> placed(nb, 0);
  auto walk = [&](int first, int entry) {
    int b = first;
    for (;;) {
      placed[b] = 1;
      const int end = bonds[b][0] == entry ? 1 : 0, exit = bonds[b][end];
      from.push_back(entry);
      to.push_back(exit);
      bond_of.push_back(b);
      linked.push_back(0.0);
      const int m = triplet_at[b][end];
      if (m < 0) return -1;
      const int next = arms[m][0] == b ? arms[m][1] : arms[m][0];
      if (placed[next]) return next;
      linked.back() = 1.0;
      entry = exit;
      b = next;
    }
  };
  // Open fibers from their open ends, then the closed ones (each closed at its first bond).
  for (int b = 0; b < nb; ++b)
    if (!placed[b] && (triplet_at[b][0] < 0 || triplet_at[b][1] < 0)) {
      const int next = walk(b, triplet_at[b][0] < 0 ? bonds[b][0] : bonds[b][1]);
      if (next >= 0) throw std::logic_error("fiber topology: an open fiber ran into a placed bond");
    }
  for (int b = 0; b < nb; ++b)
    if (!placed[b]) {
      const int first = static_cast<int>(bond_of.size());
      if (walk(b, bonds[b][0]) != b) throw std::logic_error("fiber topology: a closed fiber did not close at its first bond");
      closing_last.push_back(static_cast<int>(bond_of.size()) - 1);
      closing_first.push_back(first);
    }
  triplet_count = closing_last.size();
  for (double l : linked) triplet_count += l != 0.0;
  if (triplet_count != static_cast<std::size_t>(nt)) throw std::logic_error("fiber topology: a triplet is not between two bonds of its fiber");

  std::vector<std::vector<int>> incident(nodes);
  for (int k = 0; k < nb; ++k) {
    incident[from[k]].push_back(k);
    incident[to[k]].push_back(k);
  }
  node_first.push_back(0);
  for (int n = 0; n < nodes; ++n) {
    if (incident[n].empty()) continue;
    node_id.push_back(n);
    for (int k : incident[n]) {
      node_bond.push_back(k);
      node_sign.push_back(to[k] == n ? 1.0 : -1.0); // a bond from n to n (none in a network) would cancel
    }
    node_first.push_back(static_cast<int>(node_bond.size()));
  }
}

FiberScratch::FiberScratch(const FiberTopology &t)
{
  for (auto *arrays : {&d, &force, &ahead, &behind})
    for (auto &c : *arrays) c.assign(t.num_bonds(), 0.0);
  length_squared.resize(t.num_bonds());
}

namespace {

struct PassArgs {
  ImageWrap w;
  const double *x;
  const FiberTopology *t;
  double rest, ks, kb;
  FiberScratch *s;
};

// Each bond's and each triplet's arithmetic is the separate kernels' (energy/fiber_kernels.cpp),
// operation for operation, on the same vectors or their exact negatives: only the order in which
// the nodes sum the contributions differs. So a straight lattice fiber bends exactly zero, as there.
[[gnu::always_inline]] inline double bond_body(const PassArgs a)
{
  const int *from = a.t->from.data(), *to = a.t->to.data();
  const double *x = a.x;
  double *dx_ = a.s->d[0].data(), *dy_ = a.s->d[1].data(), *dz_ = a.s->d[2].data(), *l2_ = a.s->length_squared.data();
  double *fx_ = a.s->force[0].data(), *fy_ = a.s->force[1].data(), *fz_ = a.s->force[2].data();
  const ImageWrap w = a.w;
  const double ks = a.ks, rest = a.rest;
  return lane_sum(a.t->num_bonds(), [=](std::size_t b) {
    const int i = from[b], j = to[b];
    const double dx = w.x(x[3 * j] - x[3 * i]), dy = w.y(x[3 * j + 1] - x[3 * i + 1]), dz = w.z(x[3 * j + 2] - x[3 * i + 2]);
    const double l2 = dx * dx + dy * dy + dz * dz, l = std::sqrt(l2);
    const double s = l - rest, c = ks * s / l;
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

// The triplet of bonds p and q at the node where p ends and q starts (arms -d_p and d_q, so
// a.b = -d_p.d_q): its (1 + cos theta)^2 and the gradients with respect to d_p and d_q.
struct Bend {
  double e, gp[3], gq[3];
};
[[gnu::always_inline]] inline Bend bend_of_pair(const double *const d[3], const double *l2, double kb, std::size_t p, std::size_t q)
{
  const double aa = l2[p], bb = l2[q];
  const double ax = d[0][p], ay = d[1][p], az = d[2][p], bx = d[0][q], by = d[1][q], bz = d[2][q];
  // The arms' gradients q (b - c_a a), q (a - c_b b) are, in the bonds' own directions,
  // f (-d_q - c_a d_p) and f (-d_p - c_b d_q) (sign flips are exact).
  const double ab = -(ax * bx + ay * by + az * bz);
  const double inv = 1.0 / std::sqrt(aa * bb);
  const double s = 1.0 + ab * inv;
  const double f = kb * s * inv, inv2 = inv * inv;
  const double ca = ab * bb * inv2, cb = ab * aa * inv2;
  return {s * s, {f * (-bx - ca * ax), f * (-by - ca * ay), f * (-bz - ca * az)}, {f * (-ax - cb * bx), f * (-ay - cb * by), f * (-az - cb * bz)}};
}

[[gnu::always_inline]] inline double triplet_body(const PassArgs a)
{
  const double *const d[3] = {a.s->d[0].data(), a.s->d[1].data(), a.s->d[2].data()};
  const double *l2 = a.s->length_squared.data(), *linked = a.t->linked.data();
  double *const ahead[3] = {a.s->ahead[0].data(), a.s->ahead[1].data(), a.s->ahead[2].data()};
  double *const behind[3] = {a.s->behind[0].data(), a.s->behind[1].data(), a.s->behind[2].data()};
  const double kb = a.kb;
  const std::size_t pairs = a.t->num_bonds() > 0 ? a.t->num_bonds() - 1 : 0;
  // A pair that is no triplet (bonds of two fibers) is computed and dropped by the selects.
  return lane_sum(pairs, [=](std::size_t k) {
    const Bend bend = bend_of_pair(d, l2, kb, k, k + 1);
    const bool on = linked[k] != 0.0;
    for (int c = 0; c < 3; ++c) {
      ahead[c][k] = on ? bend.gp[c] : 0.0;
      behind[c][k + 1] = on ? bend.gq[c] : 0.0;
    }
    return on ? bend.e : 0.0;
  });
}

[[gnu::always_inline]] inline void bond_total_body(const PassArgs a)
{
  const std::size_t n = a.t->num_bonds();
  for (int c = 0; c < 3; ++c) {
    double *f = a.s->force[c].data();
    const double *ahead = a.s->ahead[c].data(), *behind = a.s->behind[c].data();
#pragma omp simd
    for (std::size_t b = 0; b < n; ++b) f[b] += ahead[b] + behind[b];
  }
}

// The closing triplets of closed fibers (a few): their energy, added to their bonds' forces.
double closing_body(const PassArgs a)
{
  const double *const d[3] = {a.s->d[0].data(), a.s->d[1].data(), a.s->d[2].data()};
  double e = 0;
  for (std::size_t c = 0; c < a.t->closing_last.size(); ++c) {
    const int p = a.t->closing_last[c], q = a.t->closing_first[c];
    const Bend bend = bend_of_pair(d, a.s->length_squared.data(), a.kb, p, q);
    e += bend.e;
    for (int i = 0; i < 3; ++i) {
      a.s->force[i][p] += bend.gp[i];
      a.s->force[i][q] += bend.gq[i];
    }
  }
  return e;
}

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
  sums.bend += closing_body(a);
  node_body(a, g);
  return sums;
}

[[gnu::target("avx512f,avx512dq,avx512vl,prefer-vector-width=512")]] FiberSums fiber_avx512(const PassArgs a, double *g) { return fiber_body(a, g); }
[[gnu::target("avx2")]] FiberSums fiber_avx2(const PassArgs a, double *g) { return fiber_body(a, g); }
FiberSums fiber_portable(const PassArgs a, double *g) { return fiber_body(a, g); }

} // namespace

FiberSums fiber_pass(const Box &box, const double *x, const FiberTopology &t, double rest, double ks, double kb, FiberScratch &s,
                     double *g)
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
