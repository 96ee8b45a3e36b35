// Voronoi spheroid generation: cell counts against (4/3) pi R^3, the Poisson-Voronoi bulk value
// of 15.54 faces per cell, valid meshes with 4 cells per inner vertex and 3 per inner edge,
// positive cell volumes of mean 1, several spheroids, input errors, determinism; the periodic
// bulk tissue.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <numbers>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "tissue/mesh_geometry.hpp"
#include "tissue/voronoi_tissue.hpp"

namespace {

using namespace sf;

const Box kBox; // L = 32

double sphere_cells(double r) { return 4.0 / 3.0 * std::numbers::pi * r * r * r; }

TEST(TissueGeneration, CellCountsMatchTheSphereVolume)
{
  // The kept count fluctuates (sd ~ 10 cells at R = 3, ~ 28 at R = 6), so single seeds are
  // printed and the mean over enough seeds that +-5 % is >= 2.5 standard errors is tested.
  struct Case {
    double r;
    int expected, seeds;
  } cases[] = {{3.0, 113, 30}, {3.78, 226, 15}, {4.77, 455, 8}, {6.0, 905, 4}};
  for (const auto &cs : cases) {
    EXPECT_EQ(std::lround(sphere_cells(cs.r)), cs.expected);
    double sum = 0;
    for (int s = 0; s < cs.seeds; ++s) {
      const int n = build_voronoi_tissue(kBox, {{{0, 0, 0}, cs.r}}, 100 + s).mesh.num_cells();
      if (s == 0) std::cout << "R = " << cs.r << ": " << n << " cells (seed 100), expected " << cs.expected << "\n";
      sum += n;
    }
    const double mean = sum / cs.seeds;
    std::cout << "R = " << cs.r << ": mean " << mean << " cells over " << cs.seeds << " seeds\n";
    EXPECT_NEAR(mean, cs.expected, 0.05 * cs.expected) << "R = " << cs.r;
  }
}

TEST(TissueGeneration, BulkFacesPerCellIsPoissonVoronoi)
{
  // Cube of side 20 (8000 seeds), cells at least 3 from its faces (~2700): sd of the mean
  // ~ 0.07.
  const double f = bulk_faces_per_cell(1, 20.0, 3.0);
  std::cout << "bulk faces per cell: " << f << "\n";
  EXPECT_NEAR(f, 15.54, 0.3);
  // The unrelaxed spheroid's cells are bulk cells: their face count has the same mean.
  const VertexMesh m = build_voronoi_tissue(kBox, {{{0, 0, 0}, 6.0}}, 2).mesh;
  const double spheroid_f = static_cast<double>(m.cell_polygons.size()) / m.num_cells();
  std::cout << "R = 6 spheroid faces per cell: " << spheroid_f << "\n";
  EXPECT_NEAR(spheroid_f, 15.54, 0.4);
}

// Number of distinct cells around each vertex, and of polygons along each edge.
std::vector<int> cells_per_vertex(const VertexMesh &m)
{
  std::vector<std::vector<int>> vertex_cells(m.num_vertices);
  for (int c = 0; c < m.num_cells(); ++c)
    for (int i = m.cell_offsets[c]; i < m.cell_offsets[c + 1]; ++i) {
      const int p = m.cell_polygons[i];
      for (int k = 0; k < m.polygon_size(p); ++k) vertex_cells[m.polygon_loop(p)[k]].push_back(c);
    }
  std::vector<int> counts;
  for (auto &cells : vertex_cells) {
    std::sort(cells.begin(), cells.end());
    counts.push_back(static_cast<int>(std::unique(cells.begin(), cells.end()) - cells.begin()));
  }
  return counts;
}

std::vector<int> polygons_per_edge(const VertexMesh &m)
{
  std::vector<int> counts(m.edges.size(), 0);
  for (int p = 0; p < m.num_polygons(); ++p)
    for (int k = 0; k < m.polygon_size(p); ++k) ++counts[m.polygon_edges[m.polygon_offsets[p] + k]];
  return counts;
}

TEST(TissueGeneration, InnerVerticesAreInFourCellsAndInnerEdgesInThree)
{
  const VoronoiTissue t = build_voronoi_tissue(kBox, {{{0, 0, 0}, 4.77}}, 3);
  const VertexMesh &m = t.mesh;
  ASSERT_EQ(m.validate(), "");
  std::vector<std::uint8_t> on_surface(m.num_vertices, 0);
  for (int p = 0; p < m.num_polygons(); ++p)
    if (m.exterior[p])
      for (int k = 0; k < m.polygon_size(p); ++k) on_surface[m.polygon_loop(p)[k]] = 1;
  const std::vector<int> vertex_cells = cells_per_vertex(m), edge_polygons = polygons_per_edge(m);
  int inner_vertices = 0, inner_edges = 0;
  for (int v = 0; v < m.num_vertices; ++v) {
    if (on_surface[v]) continue;
    EXPECT_EQ(vertex_cells[v], 4) << "vertex " << v;
    ++inner_vertices;
  }
  for (std::size_t e = 0; e < m.edges.size(); ++e) {
    if (on_surface[m.edges[e][0]] && on_surface[m.edges[e][1]]) continue;
    EXPECT_EQ(edge_polygons[e], 3) << "edge " << e;
    ++inner_edges;
  }
  EXPECT_GT(inner_vertices, 1000);
  EXPECT_GT(inner_edges, 2000);
}

// A periodic bulk tissue tiles its box: L^3 cells, no exterior polygon, every vertex in 4 cells
// and every edge in 3 polygons (also across the x, y and z boundaries), volumes summing to L^3,
// Poisson-Voronoi faces per cell.
TEST(TissueGeneration, PeriodicBulkTissueTilesTheBox)
{
  Box box;
  box.L = 7;
  box.periodic_z = true;
  const VoronoiTissue t = build_periodic_bulk_tissue(box, 5);
  const VertexMesh &m = t.mesh;
  ASSERT_EQ(m.validate(), "");
  EXPECT_EQ(m.num_cells(), 343);
  EXPECT_EQ(std::count(m.exterior.begin(), m.exterior.end(), 1), 0);
  for (int count : cells_per_vertex(m)) EXPECT_EQ(count, 4);
  for (int count : polygons_per_edge(m)) EXPECT_EQ(count, 3);
  // Euler for the 3-torus: V - E + F - C = 0.
  EXPECT_EQ(m.num_vertices - static_cast<long>(m.edges.size()) + m.num_polygons() - m.num_cells(), 0);
  const MeshPositions mp{m, box, t.positions.data()};
  double total = 0, vmin = 1e300;
  int across_z = 0;
  for (int c = 0; c < m.num_cells(); ++c) {
    total += cell_volume(mp, c);
    vmin = std::min(vmin, cell_volume(mp, c));
    double lo = 1e300, hi = -1e300;
    for (int i = m.cell_offsets[c]; i < m.cell_offsets[c + 1]; ++i)
      for (int k = 0; k < m.polygon_size(m.cell_polygons[i]); ++k) {
        const double z = t.positions[3 * m.polygon_loop(m.cell_polygons[i])[k] + 2];
        lo = std::min(lo, z);
        hi = std::max(hi, z);
      }
    across_z += hi - lo > 0.5 * box.L; // a cell measured whole only through the periodic z
  }
  EXPECT_NEAR(total, 343.0, 1e-9);
  EXPECT_GT(vmin, 0.0);
  EXPECT_GT(across_z, 0);
  // Mean faces per cell: 15.54 for Poisson-Voronoi; sd of a 343-cell mean ~ 0.09.
  const double faces = static_cast<double>(m.cell_polygons.size()) / m.num_cells();
  std::cout << "periodic bulk L = 7: faces per cell " << faces << ", cells across z " << across_z << "\n";
  EXPECT_NEAR(faces, 15.54, 0.4);
  // The same seed gives the same tissue.
  const VoronoiTissue again = build_periodic_bulk_tissue(box, 5);
  EXPECT_EQ(again.positions, t.positions);
  EXPECT_EQ(again.mesh.polygon_vertices, m.polygon_vertices);
}

TEST(TissueGeneration, PeriodicBulkTissueInputErrors)
{
  auto error_of = [](Box box) -> std::string {
    try {
      build_periodic_bulk_tissue(box, 1);
    } catch (const InputError &e) {
      return e.what();
    }
    return "no error";
  };
  Box flat; // not periodic in z
  EXPECT_NE(error_of(flat).find("periodic in z"), std::string::npos);
  Box tiny;
  tiny.L = 4;
  tiny.periodic_z = true;
  EXPECT_NE(error_of(tiny).find("below 5"), std::string::npos);
}

TEST(TissueGeneration, CellVolumesArePositiveWithMeanOne)
{
  const VoronoiTissue t = build_voronoi_tissue(kBox, {{{0, 0, 0}, 6.0}}, 4);
  const MeshPositions mp{t.mesh, kBox, t.positions.data()};
  double sum = 0, vmin = 1e300;
  for (int c = 0; c < t.mesh.num_cells(); ++c) {
    const double v = cell_volume(mp, c);
    vmin = std::min(vmin, v);
    sum += v;
  }
  EXPECT_GT(vmin, 0.0);
  // Poisson-Voronoi cell volumes have a coefficient of variation of 0.42: sd of the mean 0.014.
  EXPECT_NEAR(sum / t.mesh.num_cells(), 1.0, 0.05);
  // Every kept seed lies within the radius.
  for (int c = 0; c < t.mesh.num_cells(); ++c)
    EXPECT_LT(norm(t.cell_seeds[c]), 6.0);
}

TEST(TissueGeneration, SeveralSpheroidsAcrossThePeriodicBoundary)
{
  // One spheroid centred on the x = +-16 boundary, one inside: one mesh, cells labelled.
  const std::vector<SpheroidPlacement> placements = {{{16.0, 0, 0}, 3.0}, {{0, 5, 2}, 3.78}};
  const VoronoiTissue t = build_voronoi_tissue(kBox, placements, 6);
  ASSERT_EQ(t.mesh.validate(), "");
  const int first = static_cast<int>(std::count(t.cell_spheroid.begin(), t.cell_spheroid.end(), 0));
  const int second = static_cast<int>(std::count(t.cell_spheroid.begin(), t.cell_spheroid.end(), 1));
  EXPECT_EQ(first + second, t.mesh.num_cells());
  EXPECT_NEAR(first, 113, 35);
  EXPECT_NEAR(second, 226, 50);
  // No polygon joins the two spheroids.
  for (int p = 0; p < t.mesh.num_polygons(); ++p) {
    if (!t.mesh.exterior[p]) {
      EXPECT_EQ(t.cell_spheroid[t.mesh.polygon_cells[p][0]], t.cell_spheroid[t.mesh.polygon_cells[p][1]]);
    }
  }
  for (int c = 0; c < t.mesh.num_cells(); ++c) {
    const Vec3 centre = placements[t.cell_spheroid[c]].centre;
    EXPECT_LT(norm(t.cell_seeds[c] - centre), placements[t.cell_spheroid[c]].radius);
  }
}

TEST(TissueGeneration, SameSeedSameTissue)
{
  const VoronoiTissue a = build_voronoi_tissue(kBox, {{{1, 2, 3}, 3.0}}, 9);
  const VoronoiTissue b = build_voronoi_tissue(kBox, {{{1, 2, 3}, 3.0}}, 9);
  const VoronoiTissue c = build_voronoi_tissue(kBox, {{{1, 2, 3}, 3.0}}, 10);
  EXPECT_EQ(a.positions, b.positions);
  EXPECT_EQ(a.mesh.polygon_vertices, b.mesh.polygon_vertices);
  EXPECT_EQ(a.mesh.cell_polygons, b.mesh.cell_polygons);
  EXPECT_NE(a.positions, c.positions);
}

std::string error_of(const std::vector<SpheroidPlacement> &placements, double margin = 3.0)
{
  try {
    build_voronoi_tissue(kBox, placements, 1, margin);
  } catch (const InputError &e) {
    return e.what();
  }
  return "no error";
}

TEST(TissueGeneration, InputErrors)
{
  EXPECT_NE(error_of({{{0, 0, 0}, 3.0}, {{5, 0, 0}, 3.0}}).find("overlap"), std::string::npos);
  // Overlap through the periodic boundary (x = 15 and x = -15 are 2 apart).
  EXPECT_NE(error_of({{{15, 0, 0}, 3.0}, {{-15, 0, 0}, 3.0}}).find("overlap"), std::string::npos);
  EXPECT_NE(error_of({{{0, 0, 0}, -1.0}}).find("radius"), std::string::npos);
  EXPECT_NE(error_of({{{0, 0, 0}, 3.0}}, 2.0).find("margin"), std::string::npos);
  EXPECT_NE(error_of({}).find("no spheroid"), std::string::npos);
  // Bulk cells next to the hull of the seeds are unbounded: a clear error, not a bad mesh.
  try {
    bulk_faces_per_cell(1, 6.0, 0.0);
    ADD_FAILURE() << "no error for cells touching the hull";
  } catch (const InputError &e) {
    EXPECT_NE(std::string(e.what()).find("unbounded"), std::string::npos) << e.what();
  }
}

} // namespace
