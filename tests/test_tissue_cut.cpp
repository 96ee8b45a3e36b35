// Spheroids cut from a bulk tissue: a 2 x 2 x 2 block of unit cubes out of a periodic cube
// lattice (8 cells, 27 vertices, 24 exterior unit squares, volume 8), a Voronoi bulk piece whose
// cells keep their bulk volumes and areas and whose exterior is exactly the faces it shared with
// removed cells, the input errors, and the bulk source of the composite scene's spheroids.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "core/error.hpp"
#include "scene/spheroid_tissue.hpp"
#include "tissue/mesh_geometry.hpp"
#include "tissue/tissue_cut.hpp"
#include "tissue/voronoi_tissue.hpp"
#include "tissue_fixtures.hpp"

namespace {

using namespace sf;

Box bulk_box(double side)
{
  Box b;
  b.L = side;
  b.periodic_z = true;
  return b;
}

TEST(TissueCut, CubeBlockOutOfAPeriodicCubeLattice)
{
  std::vector<double> x;
  const VertexMesh lattice = test::periodic_cubes(4, x);
  const Box box = bulk_box(4);
  ASSERT_EQ(lattice.validate(), "");
  // Cube centres at (+-0.5, +-0.5, +-0.5) lie 0.866 from the origin, the next ones 1.66.
  VertexMesh piece;
  std::vector<double> px;
  const Vec3 to{10, -3, 2};
  const std::vector<int> kept = append_sphere_cut(box, lattice, x, {0, 0, 0}, 0.9, to, piece, px);
  piece.build_incidence();
  ASSERT_EQ(piece.validate(), "");
  EXPECT_EQ(kept.size(), 8u);
  EXPECT_EQ(piece.num_cells(), 8);
  EXPECT_EQ(piece.num_vertices, 27);
  EXPECT_EQ(piece.num_polygons(), 24 + 12);
  const MeshPositions mp{piece, Box{}, px.data()};
  int exterior = 0;
  double exterior_area = 0, volume = 0;
  for (int p = 0; p < piece.num_polygons(); ++p)
    if (piece.exterior[p]) {
      ++exterior;
      exterior_area += polygon_area(mp, p);
    }
  for (int c = 0; c < piece.num_cells(); ++c) {
    EXPECT_NEAR(cell_volume(mp, c), 1.0, 1e-14);
    EXPECT_NEAR(cell_area(mp, c), 6.0, 1e-14);
    volume += cell_volume(mp, c);
  }
  EXPECT_EQ(exterior, 24);
  EXPECT_NEAR(exterior_area, 24.0, 1e-13);
  EXPECT_NEAR(volume, 8.0, 1e-13);
  // The block is [-1, 1]^3 moved to `to`.
  for (int v = 0; v < piece.num_vertices; ++v) {
    EXPECT_LE(std::fabs(px[3 * v] - to.x), 1.0 + 1e-15);
    EXPECT_LE(std::fabs(px[3 * v + 1] - to.y), 1.0 + 1e-15);
    EXPECT_LE(std::fabs(px[3 * v + 2] - to.z), 1.0 + 1e-15);
  }
}

TEST(TissueCut, InputErrors)
{
  std::vector<double> x;
  const VertexMesh lattice = test::periodic_cubes(4, x);
  VertexMesh piece;
  std::vector<double> px;
  // No cube centre within 0.5 of the origin.
  EXPECT_THROW(append_sphere_cut(bulk_box(4), lattice, x, {0, 0, 0}, 0.5, {0, 0, 0}, piece, px), InputError);
  // R = 2 keeps cubes reaching x = +-2, half the box: the piece would touch its own image.
  EXPECT_THROW(append_sphere_cut(bulk_box(4), lattice, x, {0, 0, 0}, 2.0, {0, 0, 0}, piece, px), InputError);
}

TEST(TissueCut, VoronoiPieceKeepsItsBulkCells)
{
  const Box box = bulk_box(9);
  const VoronoiTissue bulk = build_periodic_bulk_tissue(box, 2);
  VertexMesh piece;
  std::vector<double> px;
  const std::vector<int> kept = append_sphere_cut(box, bulk.mesh, bulk.positions, {0.3, -0.2, 0.1}, 3.0, {1, 2, 3}, piece, px);
  piece.build_incidence();
  ASSERT_EQ(piece.validate(), "");
  // (4/3) pi 3^3 = 113 cells expected at density 1 (sd ~ 10 for one seed).
  EXPECT_NEAR(static_cast<double>(kept.size()), 4.0 / 3.0 * std::numbers::pi * 27, 40);
  const MeshPositions bulk_mp{bulk.mesh, box, bulk.positions.data()}, piece_mp{piece, Box{}, px.data()};
  std::vector<char> is_kept(bulk.mesh.num_cells(), 0);
  for (std::size_t i = 0; i < kept.size(); ++i) {
    is_kept[kept[i]] = 1;
    EXPECT_NEAR(cell_volume(piece_mp, static_cast<int>(i)), cell_volume(bulk_mp, kept[i]), 1e-12);
    EXPECT_NEAR(cell_area(piece_mp, static_cast<int>(i)), cell_area(bulk_mp, kept[i]), 1e-12);
    EXPECT_LT(norm(cell_vertex_mean(piece_mp, static_cast<int>(i)) - Vec3{1, 2, 3}), 3.0);
  }
  // The piece's exterior is the bulk's faces between a kept and a removed cell.
  double boundary_area = 0, exterior_area = 0;
  int boundary = 0, exterior = 0;
  for (int p = 0; p < bulk.mesh.num_polygons(); ++p) {
    const auto [a, b] = bulk.mesh.polygon_cells[p];
    if (is_kept[a] != is_kept[b]) {
      ++boundary;
      boundary_area += polygon_area(bulk_mp, p);
    }
  }
  for (int p = 0; p < piece.num_polygons(); ++p)
    if (piece.exterior[p]) {
      ++exterior;
      exterior_area += polygon_area(piece_mp, p);
    }
  EXPECT_EQ(exterior, boundary);
  EXPECT_NEAR(exterior_area, boundary_area, 1e-10);
}

TEST(TissueCut, BulkSourceFillsEachPlacement)
{
  SpheroidSpec sph;
  sph.source = SpheroidSource::Bulk;
  sph.bulk_relax_time = 0.5;
  sph.prerelax_time = 0;
  const std::vector<SpheroidPlacement> placements = {{{-8, 0, 0}, 2.5}, {{8, 3, 0}, 2.0}};
  EXPECT_EQ(bulk_side_for_radius(2.5), 9.0);
  EXPECT_EQ(bulk_side_for_radius(0.2), 5.0);
  const Box box; // L = 32
  const VoronoiTissue t = build_spheroid_tissue(box, sph, placements, 7, false);
  ASSERT_EQ(t.mesh.validate(), "");
  ASSERT_EQ(static_cast<int>(t.cell_spheroid.size()), t.mesh.num_cells());
  const MeshPositions mp{t.mesh, box, t.positions.data()};
  int cells[2] = {0, 0};
  for (int c = 0; c < t.mesh.num_cells(); ++c) {
    const int s = t.cell_spheroid[c];
    ++cells[s];
    EXPECT_LT(norm(box.delta(placements[s].centre, cell_vertex_mean(mp, c))), placements[s].radius);
    EXPECT_GT(cell_volume(mp, c), 0);
  }
  EXPECT_NEAR(cells[0], 4.0 / 3.0 * std::numbers::pi * 2.5 * 2.5 * 2.5, 25);
  EXPECT_NEAR(cells[1], 4.0 / 3.0 * std::numbers::pi * 8, 15);
  // Each connected exterior patch of a cell is merged into one polygon: no two exterior polygons
  // of one cell share an edge.
  std::vector<int> exterior_cell_of_edge(t.mesh.edges.size(), -1);
  int shared = 0;
  for (int p = 0; p < t.mesh.num_polygons(); ++p) {
    if (!t.mesh.exterior[p]) continue;
    for (int k = t.mesh.polygon_offsets[p]; k < t.mesh.polygon_offsets[p + 1]; ++k) {
      int &owner = exterior_cell_of_edge[t.mesh.polygon_edges[k]];
      shared += owner == t.mesh.polygon_cells[p][0];
      owner = t.mesh.polygon_cells[p][0];
    }
  }
  EXPECT_EQ(shared, 0);
  // Same seed, same cells.
  const VoronoiTissue again = build_spheroid_tissue(box, sph, placements, 7, false);
  EXPECT_EQ(again.positions, t.positions);
}

} // namespace
