// Network construction: exact counts of the undiluted FCC fiber lattice, its geometry, the mean
// coordination of the diluted lattice, reproducibility and matched (intact / voided) networks,
// the cavity placement and carving rules, node orderings and the random number generator.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <map>
#include <numeric>
#include <set>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/rng.hpp"
#include "energy/bend_term.hpp"
#include "energy/spring_term.hpp"
#include "network/cavities.hpp"
#include "network/fcc_builder.hpp"
#include "network/ordering.hpp"
#include "network/spanning_fibers.hpp"
#include "scene/fiber_scene.hpp"

namespace {

using namespace sf;

// ---------------------------------------------------------------------------------------------
// Geometric keys, independent of node numbering. Reference positions are odd integers, so all
// keys are exact integers; x and y are reduced modulo L.

using Key3 = std::array<int, 3>;
using BondKey = std::array<int, 4>;    // bond midpoint (integer coordinates) + axis index
using TripletKey = std::array<int, 4>; // centre site + axis index

int mod_l(long v, int L) { return static_cast<int>(((v % L) + L) % L); }

Key3 site_key(const FiberNetwork &net, int node)
{
  const int L = static_cast<int>(net.box.L);
  const Vec3 p = net.position[node];
  return {mod_l(std::lround(p.x), L), mod_l(std::lround(p.y), L), static_cast<int>(std::lround(p.z))};
}

// Axis index of a bond vector d (lattice step = 2 coordinate units), or -1 if d is not +-2 times
// one of the six FCC axes.
int axis_of(Vec3 d)
{
  for (int a = 0; a < 6; ++a)
    for (int s : {1, -1}) {
      bool match = true;
      for (int c = 0; c < 3; ++c) match = match && d[c] == 2.0 * s * kFccAxes[a][c];
      if (match) return a;
    }
  return -1;
}

int bond_axis(const FiberNetwork &net, int i, int j) { return axis_of(net.box.delta(net.position[i], net.position[j])); }

// A bond is identified by its midpoint and axis (each (site, axis) has at most one bond in the +
// direction, and no two bonds share a midpoint: derived in BondKeysAreUnique below).
BondKey bond_key(const FiberNetwork &net, const std::array<int, 2> &b)
{
  const int L = static_cast<int>(net.box.L);
  const Vec3 d = net.box.delta(net.position[b[0]], net.position[b[1]]);
  const Vec3 m = net.position[b[0]] + 0.5 * d;
  return {mod_l(std::lround(m.x), L), mod_l(std::lround(m.y), L), static_cast<int>(std::lround(m.z)), axis_of(d)};
}

TripletKey triplet_key(const FiberNetwork &net, const std::array<int, 3> &t)
{
  const Key3 c = site_key(net, t[1]);
  return {c[0], c[1], c[2], bond_axis(net, t[0], t[1])};
}

std::set<BondKey> bond_keys(const FiberNetwork &net)
{
  std::set<BondKey> s;
  for (const auto &b : net.bonds) s.insert(bond_key(net, b));
  return s;
}

std::set<TripletKey> triplet_keys(const FiberNetwork &net)
{
  std::set<TripletKey> s;
  for (const auto &t : net.triplets) s.insert(triplet_key(net, t));
  return s;
}

// Phantom-node identities: for each node its site and the keys of its bonds, as a sorted list
// (a multiset over nodes, independent of numbering). `keep` optionally filters the bonds.
using NodeIdentity = std::pair<Key3, std::vector<BondKey>>;
std::vector<NodeIdentity> node_identities(const FiberNetwork &net, const std::vector<std::uint8_t> *keep_node = nullptr,
                                          const std::set<BondKey> *keep_bonds = nullptr)
{
  std::vector<std::vector<BondKey>> inc(net.num_nodes());
  for (const auto &b : net.bonds) {
    const BondKey k = bond_key(net, b);
    if (keep_bonds && !keep_bonds->count(k)) continue;
    inc[b[0]].push_back(k);
    inc[b[1]].push_back(k);
  }
  std::vector<NodeIdentity> ids;
  for (int i = 0; i < net.num_nodes(); ++i) {
    if (keep_node && !(*keep_node)[i]) continue;
    std::sort(inc[i].begin(), inc[i].end());
    ids.push_back({site_key(net, i), inc[i]});
  }
  std::sort(ids.begin(), ids.end());
  return ids;
}

// Independent minimum-image distance (rounding formula, not Box::delta's branch).
double min_image_distance(const Box &box, Vec3 a, Vec3 b)
{
  double dx = a.x - b.x, dy = a.y - b.y;
  dx -= box.L * std::round(dx / box.L);
  dy -= box.L * std::round(dy / box.L);
  const double dz = a.z - b.z;
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

bool inside_any(const Box &box, Vec3 r, const std::vector<Cavity> &cavities)
{
  for (const auto &c : cavities)
    if (min_image_distance(box, r, c.centre) < c.radius) return true;
  return false;
}

// ---------------------------------------------------------------------------------------------
// The undiluted lattice, p = 1, L = 32.

TEST(NetworkBuilder, UndilutedLatticeCounts)
{
  // Hand count. Sites at odd coordinates -15..15: 16 per axis, FCC parity (u + v + w even) keeps
  // half of 16^3: 2048 sites, 3 phantom nodes each: 6144 nodes.
  // Bonds (one per site and axis in the + direction, when the neighbour exists):
  //   (1,1,0), (1,-1,0): no z component, x and y periodic: every site has one: 2 x 2048 = 4096;
  //   (1,0,+-1), (0,1,+-1): each bond joins two adjacent layers (z is not periodic), so every
  //   one of the 15 layer gaps carries one bond per site of a layer, 128: 15 x 128 = 1920 per
  //   axis, 4 x 1920 = 7680.  Total 4096 + 7680 = 11776.
  // Fixed nodes: the layers z = +-15, 2 x 128 sites x 3 = 768.
  // Triplets (two consecutive bonds of one axis through a site with both neighbours): in-plane
  // axes, every site: 2 x 2048 = 4096; z axes, the 14 interior layers: 4 x 14 x 128 = 7168;
  // total 11264.
  const int sites_per_axis = 16, sites = sites_per_axis * sites_per_axis * sites_per_axis / 2;
  const int per_layer = sites_per_axis * sites_per_axis / 2;
  ASSERT_EQ(sites, 2048);
  ASSERT_EQ(per_layer, 128);
  const FiberNetwork net = build_fcc_network({32.0, 1.0, 1});
  EXPECT_EQ(net.box.L, 32.0);
  EXPECT_EQ(net.box.H, 30.0);
  EXPECT_EQ(net.num_nodes(), 3 * sites);
  EXPECT_EQ(net.num_nodes(), 6144);
  EXPECT_EQ(net.num_bonds(), 2 * sites + 4 * 15 * per_layer);
  EXPECT_EQ(net.num_bonds(), 11776);
  int fixed = 0;
  for (auto f : net.fixed) fixed += f;
  EXPECT_EQ(fixed, 2 * per_layer * 3);
  EXPECT_EQ(fixed, 768);
  EXPECT_EQ(static_cast<int>(net.triplets.size()), 2 * sites + 4 * 14 * per_layer);
  EXPECT_EQ(static_cast<int>(net.triplets.size()), 11264);
  EXPECT_EQ(net.fixed.size(), net.position.size());
  EXPECT_EQ(net.cavity_boundary.size(), net.position.size());
  for (auto c : net.cavity_boundary) EXPECT_EQ(c, 0);
  // Per-axis bond counts.
  std::array<int, 6> per_axis{};
  for (const auto &b : net.bonds) {
    const int a = bond_axis(net, b[0], b[1]);
    ASSERT_GE(a, 0);
    ++per_axis[a];
  }
  EXPECT_EQ(per_axis[0], 2048);
  EXPECT_EQ(per_axis[1], 2048);
  for (int a = 2; a < 6; ++a) EXPECT_EQ(per_axis[a], 1920) << "axis " << a;
}

// A straight lattice line is named by its axis and the two coordinates that do not change along
// it (x - y for axis (1,1,0), taken modulo L, ...); a bond's position along its line is its
// x step for the in-plane axes and its z step (the lower site's layer) for the others.
using LineKey = std::array<int, 3>; // {axis, invariant 1, invariant 2}
LineKey line_of(const BondKey &k, int L)
{
  const int x = k[0], y = k[1], z = k[2];
  const std::array<std::array<int, 2>, 6> invariant = {{{mod_l(x - y, L), z}, {mod_l(x + y, L), z}, {mod_l(x - z, L), y},
                                                        {mod_l(x + z, L), y}, {mod_l(y - z, L), x}, {mod_l(y + z, L), x}}};
  return {k[3], invariant[k[3]][0], invariant[k[3]][1]};
}
int position_on_line(const BondKey &k, int L)
{
  const int n = L / 2;
  return kFccAxes[k[3]][2] == 0 ? mod_l(k[0], L) / 2 : (k[2] - 1 + n - 1) / 2;
}
std::map<LineKey, std::vector<BondKey>> bonds_by_line(const FiberNetwork &net)
{
  std::map<LineKey, std::vector<BondKey>> lines;
  for (const auto &b : net.bonds) {
    const BondKey k = bond_key(net, b);
    lines[line_of(k, static_cast<int>(net.box.L))].push_back(k);
  }
  return lines;
}

// With cut_every_fiber every straight lattice line loses exactly one bond.
TEST(NetworkBuilder, CutFibersRemovesOneBondFromEveryLine)
{
  const FiberNetwork net = build_fcc_network({32.0, 1.0, 1, FiberConstruction::CutEveryFiber});
  // 6 axes x 128 lines (in-plane: 2048 sites / 16 per closed line; z axes: one per bottom site).
  EXPECT_EQ(net.num_bonds(), 11776 - 6 * 128);
  std::array<int, 6> lines{};
  for (const auto &[line, bonds] : bonds_by_line(net)) {
    ++lines[line[0]];
    EXPECT_EQ(bonds.size(), line[0] < 2 ? 16u - 1 : 15u - 1) << "axis " << line[0]; // closed lines have 16 bonds, open ones 15
  }
  for (int a = 0; a < 6; ++a) EXPECT_EQ(lines[a], 128) << "axis " << a;
}

// loop_cut on the undiluted lattice. Periodic in z as well, every one of the 6 x 128 lines is a
// closed loop of 16 bonds (2048 sites, 16 per line), so every line is cut once: 768 loops. An
// in-plane line keeps 15 of its 16 bonds. A line with a z component has 15 bonds in the slab and
// a 16th across the z boundary, which the slab drops: it keeps 14 of them, or all 15 when the cut
// fell on the boundary bond (probability 1/16).
TEST(NetworkBuilder, LoopCutOnTheUndilutedLatticeCutsEveryLineOnce)
{
  const FiberNetwork net = build_fcc_network({32.0, 1.0, 1, FiberConstruction::LoopCut});
  EXPECT_EQ(net.construction.name, "loop_cut");
  EXPECT_EQ(net.construction.loops_cut, 6 * 128);
  EXPECT_EQ(net.construction.lattice_bonds, 11776);
  EXPECT_EQ(net.construction.built_bonds, net.num_bonds());
  std::array<int, 6> lines{};
  int cut_at_boundary = 0, cut_at_boundary_stretched = 0;
  for (const auto &[line, bonds] : bonds_by_line(net)) {
    ++lines[line[0]];
    if (line[0] < 2) {
      EXPECT_EQ(bonds.size(), 15u) << "in-plane line";
    } else {
      ASSERT_TRUE(bonds.size() == 14u || bonds.size() == 15u) << "axis " << line[0] << ": " << bonds.size() << " bonds";
      cut_at_boundary += bonds.size() == 15u;
      cut_at_boundary_stretched += bonds.size() == 15u && line[0] == 4;
    }
  }
  for (int a = 0; a < 6; ++a) EXPECT_EQ(lines[a], 128) << "axis " << a;
  EXPECT_EQ(net.num_bonds(), 11776 - 6 * 128 + cut_at_boundary);
  // Binomial(512, 1/16): mean 32, SD 5.5; this seed's count within 4 SD.
  EXPECT_NEAR(cut_at_boundary, 32, 22);
  // The unbroken (0, 1, 1) lines are the plate-to-plate ropes the run file reports as N_plus.
  const PlateToPlateLines ropes = count_plate_to_plate_lines(net);
  EXPECT_EQ(ropes.stretched, cut_at_boundary_stretched);
  EXPECT_EQ(count_plate_to_plate_lines(build_fcc_network({32.0, 1.0, 1})).stretched, 128);
  EXPECT_EQ(count_plate_to_plate_lines(build_fcc_network({32.0, 1.0, 1})).shortened, 128);
}

// At p < 1 the literal draws come first, so the loop-cut network of a seed is the literal one
// less one bond of some lines that the literal network has complete (16 in-plane bonds; 15 slab
// bonds for a z line, whose boundary bond is drawn separately): every complete in-plane line
// loses exactly one bond, no line loses two, nothing else changes, triplets follow the bonds.
TEST(NetworkBuilder, LoopCutRemovesOneBondFromExactlyTheCompleteLines)
{
  for (std::uint64_t seed : {3, 4}) {
    const FiberNetwork literal = build_fcc_network({32.0, 0.91, seed});
    const FiberNetwork cut = build_fcc_network({32.0, 0.91, seed, FiberConstruction::LoopCut});
    EXPECT_EQ(cut.num_nodes(), literal.num_nodes());
    const auto before = bonds_by_line(literal), after = bonds_by_line(cut);
    const std::set<BondKey> literal_keys = bond_keys(literal), cut_keys = bond_keys(cut);
    std::set<BondKey> removed;
    for (const BondKey &k : literal_keys)
      if (!cut_keys.count(k)) removed.insert(k);
    for (const BondKey &k : cut_keys) EXPECT_TRUE(literal_keys.count(k)) << "a bond that the literal network lacks";
    int complete_in_plane = 0, complete_z = 0, lost_in_plane = 0, lost_z = 0;
    for (const auto &[line, bonds] : before) {
      const bool in_plane = line[0] < 2;
      const bool complete = bonds.size() == (in_plane ? 16u : 15u);
      const std::size_t kept = after.count(line) ? after.at(line).size() : 0;
      ASSERT_LE(bonds.size() - kept, 1u) << "a line lost two bonds";
      if (!complete) {
        EXPECT_EQ(kept, bonds.size()) << "a line with an end was cut";
        continue;
      }
      (in_plane ? complete_in_plane : complete_z) += 1;
      (in_plane ? lost_in_plane : lost_z) += static_cast<int>(bonds.size() - kept);
      if (in_plane) EXPECT_EQ(kept, 15u) << "a closed in-plane loop was not cut";
    }
    EXPECT_EQ(static_cast<int>(removed.size()), lost_in_plane + lost_z);
    EXPECT_GT(complete_in_plane, 0);
    EXPECT_GT(lost_z, 0);
    // The z lines that were cut: those whose boundary bond also survived (p), each cut inside
    // the slab with probability 15/16, so lost_z <= loops_cut - complete_in_plane <= complete_z.
    EXPECT_LE(lost_z, cut.construction.loops_cut - complete_in_plane);
    EXPECT_LE(cut.construction.loops_cut - complete_in_plane, complete_z);
    // Triplets: the literal ones less those that use a removed bond.
    std::size_t expected_triplets = 0;
    for (const auto &t : literal.triplets) {
      const BondKey a = bond_key(literal, {t[0], t[1]}), b = bond_key(literal, {t[1], t[2]});
      expected_triplets += !removed.count(a) && !removed.count(b);
    }
    EXPECT_EQ(cut.triplets.size(), expected_triplets);
    EXPECT_EQ(cut.construction.retained_fraction(), static_cast<double>(cut.num_bonds()) / 11776);
  }
}

// The removed bond is uniform along its loop: at p = 1 on an L = 16 lattice every line is a loop
// of 8 bonds; the position of the missing bond (the boundary slot, position 7, for a z line that
// keeps all its slab bonds) over 100 seeds x 192 lines, a chi-squared test with 7 degrees of
// freedom at the 0.1 % level (critical value 24.32).
TEST(NetworkBuilder, LoopCutRemovesABondUniformAlongItsLoop)
{
  const int L = 16, n = L / 2;
  std::vector<int> counts(n, 0);
  int samples = 0;
  for (std::uint64_t seed = 1; seed <= 100; ++seed) {
    const FiberNetwork net = build_fcc_network({static_cast<double>(L), 1.0, seed, FiberConstruction::LoopCut});
    ASSERT_EQ(net.construction.loops_cut, 6 * 32);
    for (const auto &[line, bonds] : bonds_by_line(net)) {
      std::vector<int> present(n, 0);
      for (const BondKey &k : bonds) present[position_on_line(k, L)] = 1;
      if (kFccAxes[line[0]][2] != 0) present[n - 1] = bonds.size() == static_cast<std::size_t>(n - 2); // boundary slot
      const int missing = static_cast<int>(std::find(present.begin(), present.end(), 0) - present.begin());
      ASSERT_LT(missing, n);
      ++counts[missing];
      ++samples;
    }
  }
  ASSERT_EQ(samples, 100 * 192);
  double chi2 = 0;
  for (int c : counts) chi2 += (c - samples / double(n)) * (c - samples / double(n)) / (samples / double(n));
  EXPECT_LT(chi2, 24.32);
}

TEST(NetworkBuilder, UndilutedLatticeGeometry)
{
  const FiberNetwork net = build_fcc_network({32.0, 1.0, 4});
  const double bond = std::sqrt(8.0); // 2 sqrt 2, correctly rounded
  EXPECT_EQ(net.rest_length, bond);
  for (const auto &b : net.bonds) {
    EXPECT_NE(b[0], b[1]);
    EXPECT_EQ(norm(net.box.delta(net.position[b[0]], net.position[b[1]])), bond);
  }
  // Positions: odd integers in [-15, 15], FCC parity; fixed exactly at z = +-15.
  for (int i = 0; i < net.num_nodes(); ++i) {
    const Vec3 p = net.position[i];
    for (int c = 0; c < 3; ++c) {
      EXPECT_EQ(p[c], std::round(p[c]));
      const long v = std::lround(p[c]);
      EXPECT_EQ(std::labs(v) % 2, 1) << "node " << i;
      EXPECT_LE(std::labs(v), 15);
    }
    const long u = (std::lround(p.x) + 15) / 2, v = (std::lround(p.y) + 15) / 2, w = (std::lround(p.z) + 15) / 2;
    EXPECT_EQ((u + v + w) % 2, 0) << "node " << i;
    EXPECT_EQ(net.fixed[i] != 0, std::fabs(p.z) == 15.0) << "node " << i;
  }

  // Axes carried by each node; bonds per (node, axis) and their directions.
  const int n = net.num_nodes();
  std::vector<std::map<int, std::vector<int>>> dirs(n); // node -> axis -> signs (+1 / -1)
  for (const auto &b : net.bonds) {
    const Vec3 d = net.box.delta(net.position[b[0]], net.position[b[1]]);
    const int a = axis_of(d);
    ASSERT_GE(a, 0);
    const int s = d[0] * kFccAxes[a][0] + d[1] * kFccAxes[a][1] + d[2] * kFccAxes[a][2] > 0 ? 1 : -1;
    dirs[b[0]][a].push_back(s);
    dirs[b[1]][a].push_back(-s);
  }
  const std::vector<int> deg = net.degrees();
  std::map<Key3, std::vector<int>> axes_at_site;
  for (int i = 0; i < n; ++i) {
    EXPECT_LE(deg[i], 4);
    ASSERT_EQ(dirs[i].size(), 2u) << "node " << i << " must carry exactly two axes";
    int expected_degree = 0;
    for (const auto &[a, s] : dirs[i]) {
      axes_at_site[site_key(net, i)].push_back(a);
      const bool in_plane = kFccAxes[a][2] == 0;
      // Interior nodes, and fixed nodes along in-plane axes: one bond each way. Fixed nodes
      // along a z axis: only the bond into the slab.
      const int expected = (in_plane || !net.fixed[i]) ? 2 : 1;
      EXPECT_EQ(static_cast<int>(s.size()), expected) << "node " << i << " axis " << a;
      if (s.size() == 2) {
        EXPECT_EQ(s[0] + s[1], 0) << "node " << i << ": both bonds on one side";
      }
      expected_degree += expected;
    }
    EXPECT_EQ(deg[i], expected_degree);
    if (!net.fixed[i]) {
      EXPECT_EQ(deg[i], 4) << "interior node " << i;
    }
  }
  // The three phantom nodes of a site share the six axes.
  EXPECT_EQ(axes_at_site.size(), 2048u);
  for (auto &[site, axes] : axes_at_site) {
    std::sort(axes.begin(), axes.end());
    EXPECT_EQ(axes, (std::vector<int>{0, 1, 2, 3, 4, 5}));
  }
}

TEST(NetworkBuilder, BondKeysAreUnique)
{
  // Two bonds share a midpoint only if s' = s + e_a - e_b is a site for axes a != b, but every
  // difference e_a - e_b of two FCC axis vectors either has an odd coordinate or is (0, +-2, 0)
  // / (0, 0, +-2) in coordinates, i.e. (0, 1, 0) / (0, 0, 1) in lattice units, which breaks the
  // u + v + w parity. So the (midpoint, axis) key - even the midpoint alone - is unique.
  const FiberNetwork net = build_fcc_network({32.0, 1.0, 1});
  EXPECT_EQ(bond_keys(net).size(), net.bonds.size());
  std::set<Key3> mids;
  for (const auto &k : bond_keys(net)) mids.insert({k[0], k[1], k[2]});
  EXPECT_EQ(mids.size(), net.bonds.size());
  EXPECT_EQ(triplet_keys(net).size(), net.triplets.size());
}

// ---------------------------------------------------------------------------------------------
// The diluted lattice.

TEST(NetworkBuilder, DilutedNetworkStructure)
{
  const FiberNetwork net = build_fcc_network({32.0, 0.91, 9});
  const int n = net.num_nodes();
  EXPECT_EQ(n, 6144); // dilution removes bonds, not nodes
  EXPECT_LT(net.num_bonds(), 11776);
  std::vector<std::map<int, int>> per_axis(n);
  for (const auto &b : net.bonds) {
    EXPECT_EQ(norm(net.box.delta(net.position[b[0]], net.position[b[1]])), std::sqrt(8.0));
    const int a = bond_axis(net, b[0], b[1]);
    ASSERT_GE(a, 0);
    ++per_axis[b[0]][a];
    ++per_axis[b[1]][a];
  }
  const std::vector<int> deg = net.degrees();
  int expected_triplets = 0;
  for (int i = 0; i < n; ++i) {
    EXPECT_LE(deg[i], 4);
    EXPECT_LE(per_axis[i].size(), 2u);
    for (const auto &[a, count] : per_axis[i]) {
      EXPECT_LE(count, 2);
      expected_triplets += count == 2; // two bonds of one axis at a node form a triplet
    }
  }
  EXPECT_EQ(static_cast<int>(net.triplets.size()), expected_triplets);
  // Every triplet is two existing, collinear, opposite bonds through its centre.
  std::set<std::array<int, 2>> bonds;
  for (auto b : net.bonds) bonds.insert({std::min(b[0], b[1]), std::max(b[0], b[1])});
  for (const auto &t : net.triplets) {
    EXPECT_TRUE(bonds.count({std::min(t[0], t[1]), std::max(t[0], t[1])}));
    EXPECT_TRUE(bonds.count({std::min(t[1], t[2]), std::max(t[1], t[2])}));
    const Vec3 a = net.box.delta(net.position[t[1]], net.position[t[0]]);
    const Vec3 b = net.box.delta(net.position[t[1]], net.position[t[2]]);
    for (int c = 0; c < 3; ++c) EXPECT_EQ(a[c], -b[c]);
  }
}

TEST(NetworkBuilder, MeanCoordinationIsFourP)
{
  // Every non-fixed phantom node carries two axes with two potential bonds each, all of whose
  // partners exist in the lattice (the fixed layers are lattice sites, so the layer next to them,
  // |z| = 13, still has all four); each bond survives independently with probability p, so
  // E[degree] = 4p. Only the fixed layers (|z| = 15) have fewer potential bonds. We average over
  // the nodes with |z| <= 11, staying one more layer away from the fixed ones than necessary, as
  // a conservative margin against any boundary effect; the |z| = 13 layer is checked separately.
  // The per-seed means are independent across seeds, so the standard error is the sample
  // standard deviation over seeds / sqrt(20).
  const double p = 0.91;
  const int seeds = 20;
  std::vector<double> inner, near_fixed, z_paper;
  for (int s = 1; s <= seeds; ++s) {
    const FiberNetwork net = build_fcc_network({32.0, p, static_cast<std::uint64_t>(s)});
    const std::vector<int> deg = net.degrees();
    double sum_in = 0, sum_near = 0;
    int n_in = 0, n_near = 0;
    for (int i = 0; i < net.num_nodes(); ++i) {
      const double z = std::fabs(net.position[i].z);
      if (z <= 11) sum_in += deg[i], ++n_in;
      else if (z == 13) sum_near += deg[i], ++n_near;
    }
    EXPECT_EQ(n_in, 12 * 128 * 3);
    EXPECT_EQ(n_near, 2 * 128 * 3);
    inner.push_back(sum_in / n_in);
    near_fixed.push_back(sum_near / n_near);
    z_paper.push_back(net.coordination());
    EXPECT_EQ(net.coordination(), 2.0 * net.num_bonds() / net.num_nodes());
  }
  auto mean_se = [](const std::vector<double> &v) {
    const double m = std::accumulate(v.begin(), v.end(), 0.0) / v.size();
    double ss = 0;
    for (double x : v) ss += (x - m) * (x - m);
    return std::pair{m, std::sqrt(ss / (v.size() - 1)) / std::sqrt(static_cast<double>(v.size()))};
  };
  const auto [m_in, se_in] = mean_se(inner);
  const auto [m_near, se_near] = mean_se(near_fixed);
  const auto [m_z, se_z] = mean_se(z_paper);
  ASSERT_GT(se_in, 0.0);
  ASSERT_GT(se_near, 0.0);
  ASSERT_GT(se_z, 0.0);
  EXPECT_NEAR(m_in, 4 * p, 3 * se_in);
  EXPECT_NEAR(m_near, 4 * p, 3 * se_near);
  // The paper's z = 2 N_b / N_n counts all phantom nodes (fixed layers included): the expected
  // number of bonds is p * 11776 of 6144 nodes, E[z] = 2 p 11776 / 6144 = 3.488 for p = 0.91.
  EXPECT_NEAR(m_z, 2.0 * p * 11776 / 6144, 3 * se_z);
  std::cout << "[ coordination ] p = " << p << ": mean degree (|z| <= 11) " << m_in << " +- " << se_in
            << " (4p = " << 4 * p << "), paper z = 2 N_b / N_n = " << m_z << " +- " << se_z << "\n";
  ::testing::Test::RecordProperty("mean_degree_inner", std::to_string(m_in));
  ::testing::Test::RecordProperty("paper_z", std::to_string(m_z));
}

// ---------------------------------------------------------------------------------------------
// Reproducibility and matched scenes.

TEST(NetworkBuilder, SameSeedSameNetwork)
{
  const FiberNetwork a = build_fcc_network({32.0, 0.91, 5});
  const FiberNetwork b = build_fcc_network({32.0, 0.91, 5});
  const FiberNetwork c = build_fcc_network({32.0, 0.91, 6});
  EXPECT_EQ(a.bonds, b.bonds);
  EXPECT_EQ(a.triplets, b.triplets);
  EXPECT_EQ(a.fixed, b.fixed);
  ASSERT_EQ(a.position.size(), b.position.size());
  for (std::size_t i = 0; i < a.position.size(); ++i)
    for (int k = 0; k < 3; ++k) EXPECT_EQ(a.position[i][k], b.position[i][k]);
  EXPECT_NE(a.bonds, c.bonds);
  EXPECT_NE(a.triplets, c.triplets);
  // Different in geometric terms too, not just in numbering.
  EXPECT_NE(bond_keys(a), bond_keys(c));
  EXPECT_NE(node_identities(a), node_identities(c));
}

// Checks that `voided` is `intact` minus every node strictly inside a cavity (by brute force)
// and every bond and triplet touching one, identifying bonds, triplets and phantom nodes by
// geometry since numbering differs.
void expect_matched(const FiberNetwork &intact, const FiberNetwork &voided, const std::vector<Cavity> &cavities)
{
  ASSERT_FALSE(cavities.empty());
  std::vector<std::uint8_t> survives(intact.num_nodes());
  int removed = 0;
  for (int i = 0; i < intact.num_nodes(); ++i) {
    survives[i] = !inside_any(intact.box, intact.position[i], cavities);
    removed += !survives[i];
  }
  ASSERT_GT(removed, 0);
  EXPECT_EQ(voided.num_nodes(), intact.num_nodes() - removed);
  std::set<BondKey> kept_bonds;
  for (const auto &b : intact.bonds)
    if (survives[b[0]] && survives[b[1]]) kept_bonds.insert(bond_key(intact, b));
  std::set<TripletKey> kept_triplets;
  for (const auto &t : intact.triplets)
    if (survives[t[0]] && survives[t[1]] && survives[t[2]]) kept_triplets.insert(triplet_key(intact, t));
  EXPECT_LT(kept_bonds.size(), intact.bonds.size());
  EXPECT_EQ(bond_keys(voided), kept_bonds);
  EXPECT_EQ(voided.bonds.size(), kept_bonds.size());
  EXPECT_EQ(triplet_keys(voided), kept_triplets);
  EXPECT_EQ(voided.triplets.size(), kept_triplets.size());
  // Same phantom nodes: each survivor keeps its site and exactly its surviving bonds.
  EXPECT_EQ(node_identities(voided), node_identities(intact, &survives, &kept_bonds));
}

TEST(NetworkBuilder, CavityNetworkSharesIntactBonds)
{
  const std::uint64_t seed = 13;
  const FiberNetwork intact = build_fcc_network({32.0, 0.91, seed});
  FiberNetwork voided = build_fcc_network({32.0, 0.91, seed});
  const std::vector<Cavity> cavities = place_cavities(voided.box, 1, 4.77, seed);
  carve_cavities(voided, cavities);
  expect_matched(intact, voided, cavities);

  // The same through the scene builder, which also renumbers (nested dissection) both scenes.
  SceneSpec intact_spec, voided_spec;
  voided_spec.cavities.count = 1;
  ASSERT_EQ(voided_spec.cavities.radius, 4.77);
  const FiberScene a = build_fiber_scene(intact_spec, seed), b = build_fiber_scene(voided_spec, seed);
  EXPECT_TRUE(a.cavities.empty());
  ASSERT_EQ(b.cavities.size(), 1u);
  expect_matched(a.network, b.network, b.cavities);
  // And the intact scene is the built network of the scene's construction, relabelled.
  const FiberNetwork built = build_fcc_network({32.0, 0.91, seed, intact_spec.network.construction});
  EXPECT_EQ(bond_keys(a.network), bond_keys(built));
  EXPECT_EQ(node_identities(a.network), node_identities(built));
}

// Matched controls: with the lattice first (the default order) carving removes only cavity
// bonds, so the voided loop-cut network shares every other bond with the intact one; with the
// cavities first a line through a cavity has an end and keeps the bond the intact network lost.
TEST(NetworkBuilder, LoopCutOrderAgainstCavities)
{
  const std::uint64_t seed = 21;
  SceneSpec intact, voided, holes_first;
  for (SceneSpec *s : {&intact, &voided, &holes_first}) s->network.construction = FiberConstruction::LoopCut;
  voided.cavities.count = holes_first.cavities.count = 1;
  holes_first.network.loop_cut_cavities_first = true;
  const FiberScene a = build_fiber_scene(intact, seed), b = build_fiber_scene(voided, seed), c = build_fiber_scene(holes_first, seed);
  expect_matched(a.network, b.network, b.cavities);
  const std::set<BondKey> lattice_first = bond_keys(b.network), cavities_first = bond_keys(c.network);
  EXPECT_TRUE(std::includes(cavities_first.begin(), cavities_first.end(), lattice_first.begin(), lattice_first.end()));
  EXPECT_GT(cavities_first.size(), lattice_first.size());
  EXPECT_LT(c.network.construction.loops_cut, b.network.construction.loops_cut);
  // Every extra bond lies on a line that passes through the cavity.
  std::set<LineKey> through_cavity;
  FiberNetwork lattice = build_fcc_network({32.0, 1.0, seed});
  for (const auto &bnd : lattice.bonds)
    if (inside_any(lattice.box, lattice.position[bnd[0]], b.cavities) || inside_any(lattice.box, lattice.position[bnd[1]], b.cavities))
      through_cavity.insert(line_of(bond_key(lattice, bnd), 32));
  for (const BondKey &k : cavities_first)
    if (!lattice_first.count(k)) EXPECT_TRUE(through_cavity.count(line_of(k, 32))) << "an extra bond off the cavity's lines";
}

// ---------------------------------------------------------------------------------------------
// Cavity rules.

// p = 1 carving check including the cavity_boundary flags. At p = 1 every intact node has at
// least one bond on each of its two axes, so a phantom node is identified by (site, any axis
// it has a bond on): each axis at a site belongs to exactly one of its three nodes.
void expect_carved_exactly(const FiberNetwork &intact, const std::vector<Cavity> &cavities)
{
  FiberNetwork voided = intact;
  carve_cavities(voided, cavities);
  expect_matched(intact, voided, cavities);

  std::map<std::pair<Key3, int>, int> intact_node; // (site, axis) -> node
  std::vector<std::uint8_t> lost(intact.num_nodes(), 0);
  for (const auto &b : intact.bonds) {
    const int a = bond_axis(intact, b[0], b[1]);
    intact_node[{site_key(intact, b[0]), a}] = b[0];
    intact_node[{site_key(intact, b[1]), a}] = b[1];
    const bool in0 = inside_any(intact.box, intact.position[b[0]], cavities);
    const bool in1 = inside_any(intact.box, intact.position[b[1]], cavities);
    if (in0 != in1) lost[in0 ? b[1] : b[0]] = 1;
  }
  std::vector<int> counterpart(voided.num_nodes(), -1);
  for (const auto &b : voided.bonds) {
    const int a = bond_axis(voided, b[0], b[1]);
    for (int e : b) {
      const int m = intact_node.at({site_key(voided, e), a});
      EXPECT_TRUE(counterpart[e] < 0 || counterpart[e] == m) << "node " << e << " maps to two intact nodes";
      counterpart[e] = m;
    }
  }
  int flagged = 0, expected_flagged = 0;
  for (int i = 0; i < intact.num_nodes(); ++i) expected_flagged += lost[i];
  for (int i = 0; i < voided.num_nodes(); ++i) {
    flagged += voided.cavity_boundary[i];
    if (counterpart[i] < 0) {
      // No bond left at all: an intact node had >= 2, so it lost bonds to the cavity.
      EXPECT_TRUE(voided.cavity_boundary[i]) << "isolated survivor " << i;
      continue;
    }
    EXPECT_EQ(voided.cavity_boundary[i] != 0, lost[counterpart[i]] != 0) << "node " << i;
    EXPECT_EQ(voided.fixed[i], intact.fixed[counterpart[i]]);
  }
  EXPECT_GT(expected_flagged, 0);
  EXPECT_EQ(flagged, expected_flagged);
}

TEST(Cavities, SingleCavityIsCentredAndCarvedExactly)
{
  const FiberNetwork intact = build_fcc_network({32.0, 1.0, 7});
  const std::vector<Cavity> cav = place_cavities(intact.box, 1, 4.77, 7);
  ASSERT_EQ(cav.size(), 1u);
  EXPECT_EQ(cav[0].centre.x, 0.0);
  EXPECT_EQ(cav[0].centre.y, 0.0);
  EXPECT_EQ(cav[0].centre.z, 0.0);
  EXPECT_EQ(cav[0].radius, 4.77);
  // Hand count of the removed nodes: sites have odd coordinates with x + y + z = 3 (mod 4)
  // (lattice parity u + v + w even with u = (x + 15)/2). Inside r^2 < 4.77^2 = 22.75 lie the odd
  // points of types (1,1,1) (r^2 = 3), (3,1,1) (11) and (3,3,1) (19) with all signs; (3,3,3) and
  // (5,1,1) have r^2 = 27. Of the 8 sign choices of (+-1,+-1,+-1), sums 3 and -1 qualify: 1 + 3
  // = 4 sites. For (+-3,+-1,+-1), per position of the 3: 3+1-1 (2 ways), -3+1+1, -3-1-1: 4, times
  // 3 positions = 12. For (+-3,+-3,+-1), per position of the 1: 3+3+1, 3-3-1 (2 ways), -3-3+1: 4,
  // times 3 = 12. So 28 sites, 84 phantom nodes.
  int inside = 0;
  for (int i = 0; i < intact.num_nodes(); ++i) inside += norm(intact.position[i]) < 4.77;
  EXPECT_EQ(inside, 84);
  expect_carved_exactly(intact, cav);
  // And the diluted lattice.
  FiberNetwork diluted = build_fcc_network({32.0, 0.91, 7}), carved = diluted;
  carve_cavities(carved, cav);
  expect_matched(diluted, carved, cav);
  // No cavities: nothing changes.
  FiberNetwork same = diluted;
  carve_cavities(same, {});
  EXPECT_EQ(same.bonds, diluted.bonds);
  EXPECT_EQ(same.num_nodes(), diluted.num_nodes());
}

TEST(Cavities, SeveralCavitiesFollowThePlacementRules)
{
  const Box box; // L = 32, H = 30
  const double R = 3.0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const std::vector<Cavity> cav = place_cavities(box, 8, R, seed);
    ASSERT_EQ(cav.size(), 8u);
    for (std::size_t i = 0; i < cav.size(); ++i) {
      EXPECT_EQ(cav[i].radius, R);
      EXPECT_LE(std::fabs(cav[i].centre.z), 0.5 * box.H - 2 * R) << "seed " << seed;
      EXPECT_LE(std::fabs(cav[i].centre.x), 0.5 * box.L);
      EXPECT_LE(std::fabs(cav[i].centre.y), 0.5 * box.L);
      for (std::size_t j = 0; j < i; ++j)
        EXPECT_GT(min_image_distance(box, cav[i].centre, cav[j].centre), 2 * R) << "seed " << seed << " pair " << i << "," << j;
    }
    // Deterministic for a seed.
    const std::vector<Cavity> again = place_cavities(box, 8, R, seed);
    for (std::size_t i = 0; i < cav.size(); ++i)
      for (int k = 0; k < 3; ++k) EXPECT_EQ(again[i].centre[k], cav[i].centre[k]);
  }
  expect_carved_exactly(build_fcc_network({32.0, 1.0, 3}), place_cavities(box, 8, R, 3));
}

template <class F> std::string input_error_message(F &&f)
{
  try {
    f();
  } catch (const InputError &e) {
    return e.what();
  }
  return "";
}

TEST(Cavities, RejectsImpossibleRequests)
{
  const Box box;
  // R = 20: a centre must be 2R = 40 from the fixed layers at +-15.
  for (int count : {1, 8}) {
    const std::string m = input_error_message([&] { place_cavities(box, count, 20.0, 1); });
    EXPECT_NE(m.find("radius"), std::string::npos) << "count " << count << ": '" << m << "'";
  }
  EXPECT_NE(input_error_message([&] { place_cavities(box, 1, 0.0, 1); }), "");
  EXPECT_NE(input_error_message([&] { place_cavities(box, -1, 3.0, 1); }), "");
  EXPECT_TRUE(place_cavities(box, 0, 3.0, 1).empty());
  // 50 cavities of R = 3 are NOT impossible: the balls occupy 50 x 113.1 = 5655 of the 24576
  // available (see below), a volume fraction of 0.23, below the random-sequential-addition
  // jamming fraction of ~0.38 (about 80 balls), so the placement succeeds and obeys the rules.
  {
    const std::vector<Cavity> cav = place_cavities(box, 50, 3.0, 1);
    ASSERT_EQ(cav.size(), 50u);
    for (std::size_t i = 0; i < cav.size(); ++i) {
      EXPECT_LE(std::fabs(cav[i].centre.z), 0.5 * box.H - 6.0);
      for (std::size_t j = 0; j < i; ++j) EXPECT_GT(min_image_distance(box, cav[i].centre, cav[j].centre), 6.0);
    }
  }
  // 250 is impossible outright: the balls of radius R around centres more than 2R apart are
  // disjoint and lie in the periodic slab 32 x 32 x (H - 4R + 2R) = 32 x 32 x 24 = 24576, so at
  // most 24576 / (4/3 pi 27) = 217 fit.
  const std::string m250 = input_error_message([&] { place_cavities(box, 250, 3.0, 1); });
  EXPECT_NE(m250.find("could not place"), std::string::npos) << "'" << m250 << "'";
}

TEST(Cavities, PackedGridIsTheClosestTheRulesAllow)
{
  const Box box; // L = 32, fixed layers at z = +-15
  const std::vector<Cavity> cav = place_cavities(box, 8, 3.0, 1, true);
  ASSERT_EQ(cav.size(), 8u);
  // 2 x 2 x 2 grid of spacing 6 (1 + 1e-3) = 6.006 centred at the origin: centres at +-3.003.
  for (const Cavity &c : cav) {
    for (double v : {c.centre.x, c.centre.y, c.centre.z}) EXPECT_NEAR(std::fabs(v), 3.003, 1e-12);
    EXPECT_EQ(c.radius, 3.0);
  }
  double closest = 1e9;
  for (std::size_t i = 0; i < cav.size(); ++i)
    for (std::size_t j = 0; j < i; ++j) closest = std::min(closest, min_image_distance(box, cav[i].centre, cav[j].centre));
  EXPECT_NEAR(closest, 6.006, 1e-12);
  EXPECT_NE(input_error_message([&] { place_cavities(box, 9, 3.0, 1, true); }).find("cube number"), std::string::npos);
  // 27 cavities of R = 4: the grid reaches z = +-8.008, closer than 2R = 8 to z = +-15.
  EXPECT_NE(input_error_message([&] { place_cavities(box, 27, 4.0, 1, true); }).find("fixed layers"), std::string::npos);
}

// ---------------------------------------------------------------------------------------------
// Orderings and relabelling.

double total_energy(const FiberNetwork &net, const std::vector<double> &x)
{
  const SpringTerm s("s", TermGroup::Fiber, net.bonds, 10.0, std::vector<double>(net.bonds.size(), net.rest_length));
  const BendTerm b(net.triplets, 1.0);
  return s.energy(net.box, x.data()) + b.energy(net.box, x.data());
}

TEST(Ordering, PermutationsPreserveTheNetworkAndItsEnergy)
{
  FiberNetwork net = build_fcc_network({32.0, 0.91, 11});
  carve_cavities(net, place_cavities(net.box, 1, 4.77, 11));
  const int n = net.num_nodes();
  std::vector<double> x(3 * n);
  Rng rng(99, 5);
  for (int i = 0; i < n; ++i)
    for (int c = 0; c < 3; ++c) x[3 * i + c] = net.position[i][c] + rng.uniform(-0.3, 0.3);
  const double e0 = total_energy(net, x);
  ASSERT_GT(e0, 0.0);

  for (NodeOrdering kind : {NodeOrdering::Natural, NodeOrdering::NestedDissection, NodeOrdering::Random}) {
    const char *name = node_ordering_name(kind);
    const std::vector<int> perm = node_ordering(net, kind, 11);
    ASSERT_EQ(static_cast<int>(perm.size()), n) << name;
    std::vector<int> sorted = perm;
    std::sort(sorted.begin(), sorted.end());
    std::vector<int> iota(n);
    std::iota(iota.begin(), iota.end(), 0);
    ASSERT_EQ(sorted, iota) << name << " is not a permutation";
    if (kind == NodeOrdering::Natural) {
      EXPECT_EQ(perm, iota);
    } else {
      EXPECT_NE(perm, iota) << name;
    }

    FiberNetwork r = net;
    r.renumber(perm);
    ASSERT_EQ(r.num_nodes(), n);
    for (int i = 0; i < n; ++i) {
      for (int c = 0; c < 3; ++c) EXPECT_EQ(r.position[perm[i]][c], net.position[i][c]);
      EXPECT_EQ(r.fixed[perm[i]], net.fixed[i]);
      EXPECT_EQ(r.cavity_boundary[perm[i]], net.cavity_boundary[i]);
    }
    EXPECT_EQ(bond_keys(r), bond_keys(net)) << name;
    EXPECT_EQ(triplet_keys(r), triplet_keys(net)) << name;
    EXPECT_EQ(node_identities(r), node_identities(net)) << name;
    EXPECT_EQ(r.bonds.size(), net.bonds.size());
    EXPECT_EQ(r.triplets.size(), net.triplets.size());
    // Triplet centres stay centres.
    for (const auto &t : r.triplets) {
      const Vec3 a = r.box.delta(r.position[t[1]], r.position[t[0]]), b = r.box.delta(r.position[t[1]], r.position[t[2]]);
      for (int c = 0; c < 3; ++c) EXPECT_EQ(a[c], -b[c]);
    }
    // Energy at the relabelled perturbed configuration: only the summation order differs.
    std::vector<double> xr(3 * n);
    for (int i = 0; i < n; ++i)
      for (int c = 0; c < 3; ++c) xr[3 * perm[i] + c] = x[3 * i + c];
    EXPECT_NEAR(total_energy(r, xr), e0, 1e-12 * e0) << name;
  }
  EXPECT_THROW(parse_node_ordering("metis"), InputError);
  EXPECT_EQ(parse_node_ordering("nd"), NodeOrdering::NestedDissection);
}

// ---------------------------------------------------------------------------------------------
// Random numbers.

TEST(Rng, Mix64IsTheSplitMix64Finaliser)
{
  // Published SplitMix64 reference outputs (Vigna's splitmix64.c; Rosetta Code "Pseudo-random
  // numbers/Splitmix64"): seeded with 1234567 the generator returns 6457827717110365317,
  // 3203168211198807973, 9817491932198370423; seeded with 0 it returns 0xe220a8397b1dcdaf.
  // SplitMix64's k-th output is mix64(seed + k * 0x9e3779b97f4a7c15) with our mix64 (which adds
  // the increment first).
  const std::uint64_t gamma = 0x9e3779b97f4a7c15ULL;
  EXPECT_EQ(mix64(1234567), 6457827717110365317ULL);
  EXPECT_EQ(mix64(1234567 + gamma), 3203168211198807973ULL);
  EXPECT_EQ(mix64(1234567 + 2 * gamma), 9817491932198370423ULL);
  EXPECT_EQ(mix64(0), 0xe220a8397b1dcdafULL);
}

TEST(Rng, DeterministicAndStatisticallySane)
{
  {
    Rng a(42, 1), b(42, 1), c(42, 2), d(43, 1);
    int differ_stream = 0, differ_seed = 0;
    for (int i = 0; i < 1000; ++i) {
      const std::uint64_t va = a.next();
      EXPECT_EQ(va, b.next());
      differ_stream += va != c.next();
      differ_seed += va != d.next();
    }
    EXPECT_EQ(differ_stream, 1000);
    EXPECT_EQ(differ_seed, 1000);
    // make_rng uses the named stream numbers.
    Rng e = make_rng(42, Stream::Network), f(42, 1);
    for (int i = 0; i < 10; ++i) EXPECT_EQ(e.next(), f.next());
  }
  // Mean of N = 1e5 uniforms: standard error 1/sqrt(12 N) = 9.1e-4, so +-0.005 is 5.5 sigma.
  {
    Rng r(42, 1);
    const int N = 100000;
    double sum = 0, lo = 1, hi = 0;
    for (int i = 0; i < N; ++i) {
      const double u = r.uniform();
      sum += u;
      lo = std::min(lo, u);
      hi = std::max(hi, u);
    }
    EXPECT_NEAR(sum / N, 0.5, 0.005);
    EXPECT_GE(lo, 0.0);
    EXPECT_LT(hi, 1.0);
  }
  // below(6): each residue count is binomial(N, 1/6): mean N/6, sigma sqrt(N (1/6)(5/6)) = 117.9.
  {
    Rng r(42, 3);
    const int N = 100000;
    std::array<int, 6> hits{};
    for (int i = 0; i < N; ++i) {
      const std::uint64_t k = r.below(6);
      ASSERT_LT(k, 6u);
      ++hits[k];
    }
    const double sigma = std::sqrt(N * (1.0 / 6) * (5.0 / 6));
    for (int k = 0; k < 6; ++k) EXPECT_NEAR(hits[k], N / 6.0, 5 * sigma) << "residue " << k;
  }
  // shuffle is a permutation.
  {
    Rng r(7, 7);
    std::vector<int> v(100);
    std::iota(v.begin(), v.end(), 0);
    std::vector<int> w = v;
    r.shuffle(w.data(), w.size());
    EXPECT_NE(w, v);
    std::sort(w.begin(), w.end());
    EXPECT_EQ(w, v);
  }
}

} // namespace
