// Reconnections on a prepared Voronoi spheroid (surface patches merged): one I->H on a shrunk
// edge and the H->I that undoes it, inside the spheroid and at its boundary (the outside
// around the edge, the outside at one end), with validity, cell volume / area continuity and
// neighbour bookkeeping; the rollback of an invalid result leaves mesh and positions
// bit-identical; the surface merge.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>

#include "core/error.hpp"
#include "tissue/mesh_geometry.hpp"
#include "tissue/reconnection.hpp"
#include "tissue/reconnection_edit.hpp"
#include "tissue/reconnection_neighbours.hpp"
#include "tissue/reconnection_pattern.hpp"
#include "tissue/reconnection_surface.hpp"
#include "tissue/voronoi_tissue.hpp"
#include "reconnection_fixtures.hpp"

namespace {

using namespace sf;
using namespace sf::test;

bool neighbours(const std::vector<std::array<int, 2>> &pairs, int c, int d)
{
  return std::binary_search(pairs.begin(), pairs.end(), std::array<int, 2>{std::min(c, d), std::max(c, d)});
}

std::vector<double> cell_values(const Tissue &t, double (*measure)(const MeshPositions &, int))
{
  const MeshPositions m{t.mesh, kBox, t.x.data()};
  std::vector<double> v(t.mesh.num_cells());
  for (int c = 0; c < t.mesh.num_cells(); ++c) v[c] = measure(m, c);
  return v;
}

double max_change(const std::vector<double> &u, const std::vector<double> &v)
{
  double d = 0;
  for (std::size_t i = 0; i < u.size(); ++i) d = std::max(d, std::abs(u[i] - v[i]));
  return d;
}

void expect_identical(const Tissue &a, const Tissue &b)
{
  EXPECT_EQ(a.mesh.num_vertices, b.mesh.num_vertices);
  EXPECT_EQ(a.mesh.polygon_offsets, b.mesh.polygon_offsets);
  EXPECT_EQ(a.mesh.polygon_vertices, b.mesh.polygon_vertices);
  EXPECT_EQ(a.mesh.cell_offsets, b.mesh.cell_offsets);
  EXPECT_EQ(a.mesh.cell_polygons, b.mesh.cell_polygons);
  EXPECT_EQ(a.mesh.cell_signs, b.mesh.cell_signs);
  EXPECT_EQ(a.mesh.polygon_cells, b.mesh.polygon_cells);
  EXPECT_EQ(a.mesh.exterior, b.mesh.exterior);
  EXPECT_EQ(a.mesh.edges, b.mesh.edges);
  EXPECT_EQ(a.mesh.polygon_edges, b.mesh.polygon_edges);
  EXPECT_EQ(a.x, b.x); // bit-identical doubles
}

// Shrinks the edge of `pattern` below the threshold, sweeps (I->H), shrinks the new triangle,
// sweeps again (H->I) and checks each state.
void round_trip(Tissue t, const EdgePattern &pattern)
{
  ASSERT_GE(pattern.a, 0);
  const std::vector<std::array<int, 2>> pairs0 = neighbour_pairs(t.mesh);
  const int vertices0 = t.mesh.num_vertices, polygons0 = t.mesh.num_polygons();
  ASSERT_FALSE(pattern.cell_a >= 0 && pattern.cell_b >= 0 && neighbours(pairs0, pattern.cell_a, pattern.cell_b));
  const double threshold = kThreshold;
  Reconnector reconnector({threshold, 1.5});

  shrink(t, {pattern.a, pattern.b}, 0.5 * threshold / distance(t, pattern.a, pattern.b));
  const auto volume0 = cell_values(t, cell_volume), area0 = cell_values(t, cell_area);
  ASSERT_EQ(reconnector.sweep(kBox, t.mesh, t.x), 1);
  EXPECT_EQ(reconnector.counts().i_to_h, 1);
  EXPECT_EQ(t.mesh.validate(), "");
  EXPECT_EQ(t.mesh.num_vertices, vertices0 + 1);
  EXPECT_EQ(t.mesh.num_polygons(), polygons0 + 1);
  const int triangle = t.mesh.num_polygons() - 1;
  ASSERT_EQ(t.mesh.polygon_size(triangle), 3);
  const int *tri = t.mesh.polygon_loop(triangle);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(distance(t, tri[k], tri[(k + 1) % 3]), 1.5 * threshold, 1e-12);
  EXPECT_EQ(t.mesh.exterior[triangle] != 0, pattern.cell_a < 0 || pattern.cell_b < 0);
  // The new vertices sit within the new length of the old edge. Volumes and areas still jump a
  // little: a polygon that gains or loses a vertex moves its vertex-mean centre by O(1/n) of
  // its size, which changes its fan where it is not planar (the merged exterior polygons
  // most). Measured: up to 0.011 in volume and 0.043 in area (V0 = 1, A ~ 5.4).
  EXPECT_LT(max_change(volume0, cell_values(t, cell_volume)), kVolumeJump);
  EXPECT_LT(max_change(area0, cell_values(t, cell_area)), kAreaJump);
  const std::vector<std::array<int, 2>> pairs1 = neighbour_pairs(t.mesh);
  EXPECT_EQ(changed_pairs(pairs0, pairs1), pattern.cell_a >= 0 && pattern.cell_b >= 0 ? 1 : 0);
  if (pattern.cell_a >= 0 && pattern.cell_b >= 0) EXPECT_TRUE(neighbours(pairs1, pattern.cell_a, pattern.cell_b));

  shrink(t, {tri[0], tri[1], tri[2]}, 1.0 / 3.0);
  const auto volume1 = cell_values(t, cell_volume), area1 = cell_values(t, cell_area);
  ASSERT_EQ(reconnector.sweep(kBox, t.mesh, t.x), 1);
  EXPECT_EQ(reconnector.counts().h_to_i, 1);
  EXPECT_EQ(reconnector.counts().reversals, 1);
  EXPECT_EQ(t.mesh.validate(), "");
  EXPECT_EQ(t.mesh.num_vertices, vertices0);
  EXPECT_EQ(t.mesh.num_polygons(), polygons0);
  EXPECT_EQ(neighbour_pairs(t.mesh), pairs0);
  EXPECT_LT(max_change(volume1, cell_values(t, cell_volume)), kVolumeJump);
  EXPECT_LT(max_change(area1, cell_values(t, cell_area)), kAreaJump);
}

TEST(TissueReconnection, SurfaceMergeGivesGenericSurfaceVertices)
{
  VoronoiTissue t = build_voronoi_tissue(kBox, {{{0, 0, 0}, 3.0}}, 1);
  const int cells = t.mesh.num_cells();
  const SurfaceMergeStats stats = merge_exterior_patches(t.mesh, t.positions);
  EXPECT_EQ(t.mesh.validate(), "");
  EXPECT_EQ(t.mesh.num_cells(), cells);
  EXPECT_GT(stats.patches, 0);
  EXPECT_EQ(stats.skipped_patches, 0);
  EXPECT_EQ(static_cast<int>(t.positions.size()), 3 * t.mesh.num_vertices);
  // Every cell has at most one exterior polygon per patch: no exterior edge joins two exterior
  // polygons of one cell, so every edge is in three polygons.
  const VertexPolygons vp = vertex_polygons(t.mesh);
  int generic = 0;
  for (int v = 0; v < t.mesh.num_vertices; ++v) generic += vp.count(v) == 6;
  EXPECT_GT(generic, 0.97 * t.mesh.num_vertices);
}

TEST(TissueReconnection, InteriorEdgeRoundTrip)
{
  const Tissue t = prepared_spheroid(3.0, 2);
  round_trip(t, find_edge(t, [](const EdgePattern &p) {
               return p.a >= 0 && p.cell_a >= 0 && p.cell_b >= 0 && *std::min_element(p.around_cells.begin(), p.around_cells.end()) >= 0;
             }));
}

TEST(TissueReconnection, SurfaceEdgeRoundTrip) // the outside is one of the three "cells" around the edge
{
  Tissue t = prepared_spheroid(3.0, 2);
  const std::vector<std::array<int, 2>> pairs = neighbour_pairs(t.mesh);
  round_trip(t, find_edge(t, [&](const EdgePattern &p) {
               return p.cell_a >= 0 && p.cell_b >= 0 && !neighbours(pairs, p.cell_a, p.cell_b) &&
                      *std::min_element(p.around_cells.begin(), p.around_cells.end()) < 0;
             }));
}

TEST(TissueReconnection, EdgeEndingOnTheSurfaceRoundTrip) // the outside at one end: an exterior triangle
{
  const Tissue t = prepared_spheroid(3.0, 2);
  round_trip(t, find_edge(t, [](const EdgePattern &p) { return p.cell_a < 0 || p.cell_b < 0; }));
}

TEST(TissueReconnection, InvalidResultIsRolledBackBitIdentical)
{
  Tissue t = prepared_spheroid(3.0, 3);
  const EdgePattern p = find_edge(t, [](const EdgePattern &q) { return q.cell_a >= 0 && q.cell_b >= 0; });
  ASSERT_GE(p.a, 0);
  shrink(t, {p.a, p.b}, 0.5 * kThreshold / distance(t, p.a, p.b));
  const Tissue before = t;
  Reconnector reconnector({kThreshold, 1.5});
  reconnector.set_check([](const VertexMesh &) { return std::string("refused by the test"); });
  EXPECT_EQ(reconnector.sweep(kBox, t.mesh, t.x), 0);
  EXPECT_EQ(reconnector.counts().i_to_h + reconnector.counts().h_to_i, 0);
  const auto &r = reconnector.rejections();
  const auto rolled_back = std::find_if(r.begin(), r.end(), [](const RejectionReason &q) { return q.reason == "I->H: result failed validation (rolled back)"; });
  ASSERT_NE(rolled_back, r.end());
  EXPECT_EQ(rolled_back->count, 1);
  EXPECT_EQ(rolled_back->example, "refused by the test");
  expect_identical(t, before);
}

TEST(TissueReconnection, EndCellsThatAreNeighboursAreRejected) // they would share two polygons
{
  Tissue t = prepared_spheroid(3.0, 3);
  const std::vector<std::array<int, 2>> pairs = neighbour_pairs(t.mesh);
  const VertexPolygons vp = vertex_polygons(t.mesh);
  int found = 0;
  for (const auto &e : t.mesh.edges) {
    EdgePattern q;
    if (find_edge_pattern(t.mesh, vp, e[0], e[1], &q) == "I->H: end cells already share a polygon") {
      ++found;
      EXPECT_TRUE(neighbours(pairs, q.cell_a, q.cell_b));
    }
  }
  EXPECT_GT(found, 0);
}

TEST(TissueReconnection, UnhandledPatternIsRejectedUntouched)
{
  Tissue t = prepared_spheroid(3.0, 2);
  // An edge through the spheroid with both ends on the surface: its I->H would open a hole.
  const VertexPolygons vp = vertex_polygons(t.mesh);
  EdgePattern p;
  const auto e = std::find_if(t.mesh.edges.begin(), t.mesh.edges.end(), [&](const std::array<int, 2> &f) {
    return find_edge_pattern(t.mesh, vp, f[0], f[1], &p) == "I->H: both ends outside (would open a hole)";
  });
  ASSERT_NE(e, t.mesh.edges.end());
  const int a = (*e)[0], b = (*e)[1];
  shrink(t, {a, b}, 0.5 * kThreshold / distance(t, a, b));
  const Tissue before = t;
  Reconnector reconnector({kThreshold, 1.5});
  EXPECT_EQ(reconnector.sweep(kBox, t.mesh, t.x), 0);
  EXPECT_GE(reconnector.counts().rejected, 1);
  expect_identical(t, before);
}

TEST(TissueReconnection, ShortEdgeAtATwoEdgeVertexDissolvesIt)
{
  const Tissue original = prepared_spheroid(3.0, 2);
  const EdgePattern p = find_edge(original, [](const EdgePattern &q) { return q.cell_a >= 0 && q.cell_b >= 0; });
  ASSERT_GE(p.a, 0);
  // Split edge (a, b) by a new vertex v next to a: v has two edges, (a, v) is short.
  Tissue t = original;
  const int v = t.mesh.num_vertices++;
  for (int c = 0; c < 3; ++c) t.x.push_back(t.x[3 * p.a + c] + 0.25 * kThreshold / distance(t, p.a, p.b) * (t.x[3 * p.b + c] - t.x[3 * p.a + c]));
  std::vector<std::pair<int, std::vector<int>>> loops;
  for (int q : p.around) {
    std::vector<int> loop(t.mesh.polygon_loop(q), t.mesh.polygon_loop(q) + t.mesh.polygon_size(q));
    const int k = loop_index(t.mesh, q, p.a), n = static_cast<int>(loop.size());
    loop.insert(loop.begin() + (loop[(k + 1) % n] == p.b ? k + 1 : k), v);
    loops.emplace_back(q, std::move(loop));
  }
  replace_loops(t.mesh, loops);
  t.mesh.build_incidence();
  ASSERT_EQ(t.mesh.validate(), "");
  Reconnector reconnector({kThreshold, 1.5});
  EXPECT_EQ(reconnector.sweep(kBox, t.mesh, t.x), 1);
  EXPECT_EQ(reconnector.counts().dissolved, 1);
  EXPECT_EQ(reconnector.counts().i_to_h + reconnector.counts().h_to_i, 0);
  expect_identical(t, original);
}

TEST(TissueReconnection, SpecErrors)
{
  EXPECT_THROW(Reconnector(ReconnectionSpec{0.0, 1.5}), InputError);
  EXPECT_THROW(Reconnector(ReconnectionSpec{0.02, 1.0}), InputError);
}

} // namespace
