// Spheroid-matrix linkers: the polygon-centroid linker term (an equilateral pull by hand,
// gradient and Hessian against finite differences across the periodic boundary), each
// polygon-validity rule on a hand-made polygon, and the assignment constraints.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "core/rng.hpp"
#include "interface/linker_assignment.hpp"
#include "interface/polygon_linker_term.hpp"
#include "observe/linker_observables.hpp"
#include "term_checks.hpp"
#include "tissue/voronoi_tissue.hpp"

namespace {

using namespace sf;
using namespace sf::test;

const Box kBox; // L = 32

TEST(Linkers, EquilateralPullByHand)
{
  // Unit equilateral triangle in z = 0 (centroid at the origin), fiber node at height 2 above
  // it, rest length 1.5: E = (k/2)(2 - 1.5)^2. The stretched linker pulls the triangle up and
  // the node down: dE/dx_v = -(k 0.5 / 3) e_z for each vertex (equal shares of the centroid's
  // force), dE/dr = +k 0.5 e_z on the fiber node.
  const double r = 1.0 / std::sqrt(3.0);
  std::vector<double> x = {r, 0, 0, -0.5 * r, 0.5, 0, -0.5 * r, -0.5, 0, 0, 0, 2};
  PolygonLinkerTerm term(3.0);
  term.add(kBox, x.data(), 3, 0, {0, 1, 2});
  EXPECT_NEAR(term.linkers()[0].rest_length, 2.0, 1e-15) << "a new linker is force free";
  term.linkers()[0].rest_length = 1.5;
  std::vector<double> g(x.size(), 0.0);
  EXPECT_NEAR(term.energy_gradient(kBox, x.data(), g.data()), 0.5 * 3.0 * 0.25, 1e-15);
  for (int v = 0; v < 3; ++v) {
    EXPECT_NEAR(g[3 * v + 2], -3.0 * 0.5 / 3.0, 1e-15);
    EXPECT_NEAR(g[3 * v], 0.0, 1e-15);
  }
  EXPECT_NEAR(g[11], 3.0 * 0.5, 1e-15);
}

TEST(Linkers, LinkerForceObservableByHand)
{
  // Two linkers on one triangle (centroid at the origin), nodes at heights 2 and 3 with rest
  // lengths 1.5 and 2: forces K (0.5) and K (1), so S_L = K^2 (0.25 + 1) and
  // F_L = sqrt(S_L / (3 * 80)) with N_ref = 80 whatever the number of linkers.
  const double r = 1.0 / std::sqrt(3.0), k = 2.0;
  std::vector<double> x = {r, 0, 0, -0.5 * r, 0.5, 0, -0.5 * r, -0.5, 0, 0, 0, 2, 0, 0, 3};
  PolygonLinkerTerm term(k);
  term.add(kBox, x.data(), 3, 0, {0, 1, 2});
  term.add(kBox, x.data(), 4, 0, {0, 1, 2});
  term.linkers()[0].rest_length = 1.5;
  term.linkers()[1].rest_length = 2.0;
  const LinkerObservables o = measure_linkers(term, kBox, x.data());
  EXPECT_EQ(o.count, 2);
  EXPECT_NEAR(o.force, std::sqrt(k * k * 1.25 / 240.0), 1e-15);
  EXPECT_NEAR(o.energy, 0.5 * k * (0.25 + 1.0), 1e-14);
  EXPECT_NEAR(o.length_mean, 2.5, 1e-15);
  EXPECT_NEAR(o.rest_mean, 1.75, 1e-15);
}

struct Attached {
  VertexMesh mesh;
  std::vector<double> x; // mesh vertices, then one fiber node per linker
  std::unique_ptr<PolygonLinkerTerm> term;
};

// An R = 2 spheroid across x = 16 (stored wrapped), with a fiber node near each of the first
// `count` exterior polygons, linked and then pre-stretched (rest length 0.6 of its length).
Attached attached_spheroid(int count)
{
  VoronoiTissue t = build_voronoi_tissue(kBox, {{{16, 0, 0}, 2.0}}, 8);
  Attached a{std::move(t.mesh), std::move(t.positions), std::make_unique<PolygonLinkerTerm>(1.0)};
  Rng rng(3, 1);
  for (double &v : a.x) v += rng.uniform(-0.03, 0.03);
  const MeshPositions m{a.mesh, kBox, a.x.data(), 0};
  std::vector<int> chosen;
  for (int p = 0; p < a.mesh.num_polygons() && static_cast<int>(chosen.size()) < count; ++p)
    if (a.mesh.exterior[p]) chosen.push_back(p);
  std::vector<Vec3> nodes;
  for (int p : chosen) nodes.push_back(polygon_centroid(m, p) + Vec3{0.6, -0.7, 0.8});
  for (const Vec3 &n : nodes) a.x.insert(a.x.end(), {n.x, n.y, n.z});
  for (std::size_t i = 0; i < a.x.size(); i += 3) a.x[i] -= kBox.L * std::floor(a.x[i] / kBox.L + 0.5);
  for (std::size_t k = 0; k < chosen.size(); ++k) {
    const int p = chosen[k];
    std::vector<int> loop(a.mesh.polygon_loop(p), a.mesh.polygon_loop(p) + a.mesh.polygon_size(p));
    const int i = a.term->add(kBox, a.x.data(), a.mesh.num_vertices + static_cast<int>(k), p, loop);
    a.term->linkers()[i].rest_length *= 0.6;
  }
  return a;
}

TEST(Linkers, GradientAndHessianMatchFiniteDifferences)
{
  Attached a = attached_spheroid(6);
  ASSERT_EQ(a.term->linkers().size(), 6u);
  const int n = static_cast<int>(a.x.size() / 3);
  std::vector<std::unique_ptr<Term>> terms;
  terms.push_back(std::move(a.term));
  EXPECT_LT(gradient_error(kBox, terms, a.x, 1e-6), 1e-7);
  Energy energy(kBox, std::move(terms), make_dof_layout(std::vector<std::uint8_t>(n, 0), std::vector<std::uint8_t>(n, 1)), a.x);
  Mat H;
  ASSERT_EQ(energy.create_hessian(&H), 0);
  HessianCheck check;
  ASSERT_EQ(check_hessian(energy, H, a.x, 1e-6, &check), 0);
  EXPECT_LT(check.rel_fd, 1e-6);
  EXPECT_LT(check.asym, 1e-15) << "symmetric up to the order of summation";
  EXPECT_EQ(check.mallocs, 0.0);
  ASSERT_EQ(MatDestroy(&H), 0);
}

TEST(Linkers, RemoveKeepsTheOthers)
{
  Attached a = attached_spheroid(4);
  const PolygonLinker last = a.term->linkers().back();
  a.term->remove(1);
  ASSERT_EQ(a.term->linkers().size(), 3u);
  EXPECT_EQ(a.term->linkers()[1].fiber_node, last.fiber_node);
  EXPECT_EQ(a.term->linkers()[1].rest_length, last.rest_length);
}

// A mesh of loose polygons (no cells) for the validity rules, all in z = 0.
PolygonDefect defect_of(const std::vector<Vec3> &loop)
{
  VertexMesh mesh;
  mesh.num_vertices = static_cast<int>(loop.size());
  std::vector<int> ids(loop.size());
  std::vector<double> x;
  for (std::size_t k = 0; k < loop.size(); ++k) {
    ids[k] = static_cast<int>(k);
    x.insert(x.end(), {loop[k].x, loop[k].y, loop[k].z});
  }
  mesh.add_polygon(ids);
  return polygon_defect({mesh, kBox, x.data(), 0}, 0, PolygonValidityRule{});
}

TEST(Linkers, EachValidityRuleOnAHandMadePolygon)
{
  std::vector<Vec3> hexagon; // side 0.5: area 3 sqrt(3)/8 = 0.65, edges 0.5, angles 30 degrees
  for (int k = 0; k < 6; ++k) hexagon.push_back({0.5 * std::cos(k * M_PI / 3), 0.5 * std::sin(k * M_PI / 3), 0});
  EXPECT_EQ(defect_of(hexagon), PolygonDefect::None);
  EXPECT_EQ(defect_of({{0, 0, 0}, {1, 0, 0}}), PolygonDefect::TooFewEdges);
  // Equilateral triangle of side 0.3: area sqrt(3)/4 * 0.09 = 0.039 < 0.1.
  EXPECT_EQ(defect_of({{0, 0, 0}, {0.3, 0, 0}, {0.15, 0.3 * std::sqrt(3.0) / 2, 0}}), PolygonDefect::SmallArea);
  // Unit square with a vertex 0.01 after a corner: edge 0.01 < 0.02.
  EXPECT_EQ(defect_of({{0, 0, 0}, {0.01, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}), PolygonDefect::ShortEdge);
  // 1.6 x 0.3 rectangle: area 0.48, an edge of 1.6 > 1.5.
  EXPECT_EQ(defect_of({{0, 0, 0}, {1.6, 0, 0}, {1.6, 0.3, 0}, {0, 0.3, 0}}), PolygonDefect::LongEdge);
  // Unit square notched to (0.5, 0.52): the centre (0.5, 0.504) lies almost on the edge from
  // (1, 1) to the notch, so that triangle's angle at (1, 1) is ~0.5 degrees < 2.56.
  EXPECT_EQ(defect_of({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0.5, 0.52, 0}, {0, 1, 0}}), PolygonDefect::DegenerateTriangle);
}

struct Scene {
  VoronoiTissue tissue;
  std::vector<double> x;
  std::vector<int> eligible;
};

// An R = 3 spheroid and `n` fiber nodes 1.2 outside the centroids of its first exterior
// polygons (scene nodes after the mesh vertices).
Scene spheroid_with_nodes(int n)
{
  Scene s{build_voronoi_tissue(kBox, {{{0, 0, 0}, 3.0}}, 4), {}, {}};
  s.x = s.tissue.positions;
  const MeshPositions m{s.tissue.mesh, kBox, s.tissue.positions.data(), 0};
  for (int p = 0; p < s.tissue.mesh.num_polygons() && static_cast<int>(s.eligible.size()) < n; ++p) {
    if (!s.tissue.mesh.exterior[p]) continue;
    const Vec3 c = polygon_centroid(m, p);
    const Vec3 r = c + (1.2 / norm(c)) * c;
    s.eligible.push_back(static_cast<int>(s.x.size() / 3));
    s.x.insert(s.x.end(), {r.x, r.y, r.z});
  }
  return s;
}

LinkerOccupancy empty_occupancy(const Scene &s)
{
  return {std::vector<std::uint8_t>(s.x.size() / 3, 0), std::vector<std::uint8_t>(s.tissue.mesh.num_polygons(), 0),
          std::vector<std::uint8_t>(s.tissue.mesh.num_cells(), 0)};
}

TEST(Linkers, AssignmentObeysEveryConstraint)
{
  const Scene s = spheroid_with_nodes(60);
  const MeshPositions m{s.tissue.mesh, kBox, s.x.data(), 0};
  LinkerOccupancy occ = empty_occupancy(s);
  const auto pairs = assign_linkers(m, s.eligible, 1000, AssignmentRule{}, occ);
  ASSERT_GT(pairs.size(), 20u);
  std::set<int> nodes, polygons, cells;
  for (const auto &[node, p] : pairs) {
    EXPECT_TRUE(nodes.insert(node).second) << "two linkers on fiber node " << node;
    EXPECT_TRUE(polygons.insert(p).second) << "two linkers on polygon " << p;
    EXPECT_TRUE(cells.insert(s.tissue.mesh.polygon_cells[p][0]).second) << "two linkers on one cell";
    EXPECT_TRUE(s.tissue.mesh.exterior[p]);
    EXPECT_EQ(polygon_defect(m, p, PolygonValidityRule{}), PolygonDefect::None);
    EXPECT_LE(norm(kBox.delta(load(s.x.data(), node), polygon_centroid(m, p))), 2.0);
    EXPECT_TRUE(occ.node_taken[node] && occ.polygon_taken[p]);
  }
}

TEST(Linkers, ProposalsAreAcceptedInOrderOfSeparation)
{
  // Two nodes on the outward ray through the centroid of exterior polygon p0, 0.3 and 0.1 from
  // it: both propose p0, the nearer one gets it.
  Scene s{build_voronoi_tissue(kBox, {{{0, 0, 0}, 3.0}}, 4), {}, {}};
  s.x = s.tissue.positions;
  const MeshPositions m{s.tissue.mesh, kBox, s.x.data(), 0};
  int p0 = -1;
  for (int p = 0; p < s.tissue.mesh.num_polygons() && p0 < 0; ++p)
    if (s.tissue.mesh.exterior[p] && polygon_defect(m, p, PolygonValidityRule{}) == PolygonDefect::None) p0 = p;
  const Vec3 c = polygon_centroid(m, p0);
  for (double out : {0.3, 0.1}) {
    const Vec3 r = c + (out / norm(c)) * c;
    s.eligible.push_back(static_cast<int>(s.x.size() / 3));
    s.x.insert(s.x.end(), {r.x, r.y, r.z});
  }
  const int near_node = s.eligible[1];
  const MeshPositions m2{s.tissue.mesh, kBox, s.x.data(), 0};
  for (int p = 0; p < s.tissue.mesh.num_polygons(); ++p)
    if (s.tissue.mesh.exterior[p] && p != p0)
      ASSERT_GT(norm(polygon_centroid(m2, p) - load(s.x.data(), s.eligible[0])), 0.3) << "p0 is both nodes' nearest";
  LinkerOccupancy occ = empty_occupancy(s);
  const auto pairs = assign_linkers(m2, s.eligible, 1, AssignmentRule{}, occ);
  ASSERT_EQ(pairs.size(), 1u) << "the target caps the number of new linkers";
  EXPECT_EQ(pairs[0][0], near_node);
  EXPECT_EQ(pairs[0][1], p0);
  // With room for two, the farther node takes its next-nearest available polygon.
  LinkerOccupancy occ2 = empty_occupancy(s);
  const auto both = assign_linkers(m2, s.eligible, 2, AssignmentRule{}, occ2);
  ASSERT_EQ(both.size(), 2u);
  EXPECT_EQ(both[0][0], near_node);
  EXPECT_NE(both[1][1], p0);
  EXPECT_NE(s.tissue.mesh.polygon_cells[both[1][1]][0], s.tissue.mesh.polygon_cells[p0][0]);
}

TEST(Linkers, NothingIsAssignedBeyondRangeOrToInvalidPolygons)
{
  const Scene s = spheroid_with_nodes(20);
  const MeshPositions m{s.tissue.mesh, kBox, s.x.data(), 0};
  AssignmentRule short_range;
  short_range.max_distance = 1.0; // every node sits ~1.2 from the nearest centroid it was made for
  LinkerOccupancy occ = empty_occupancy(s);
  for (const auto &[node, p] : assign_linkers(m, s.eligible, 1000, short_range, occ))
    EXPECT_LE(norm(kBox.delta(load(s.x.data(), node), polygon_centroid(m, p))), 1.0);
  AssignmentRule nothing_valid;
  nothing_valid.validity.min_area = 100.0;
  LinkerOccupancy occ2 = empty_occupancy(s);
  EXPECT_TRUE(assign_linkers(m, s.eligible, 1000, nothing_valid, occ2).empty());
}

TEST(Linkers, TargetCountFollowsTheSurfaceArea)
{
  EXPECT_EQ(target_linker_count({4.77}), 80);
  EXPECT_EQ(target_linker_count({6.0}), 127);                                          // 80 * 36 / 22.7529 = 126.6
  EXPECT_EQ(target_linker_count(std::vector<double>(8, 3.0)), 253);                    // 80 * 72 / 22.7529 = 253.2
  EXPECT_EQ(target_linker_count({3.78}), 50);                                          // 80 * 14.2884 / 22.7529 = 50.2
}

} // namespace
