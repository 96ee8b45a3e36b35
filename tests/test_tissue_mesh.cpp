// Vertex mesh and its geometry on hand-built cells: the unit cube (A = 6, V = 1) and its
// energy, the regular truncated octahedron (shape index 5.3147), regular polygons; validate()
// on generated meshes and on deliberately broken ones.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>
#include <vector>

#include "core/error.hpp"
#include "tissue_fixtures.hpp"
#include "tissue/mesh_geometry.hpp"
#include "tissue/vertex_terms.hpp"
#include "tissue/voronoi_tissue.hpp"

namespace {

using namespace sf;

VertexMesh unit_cube(std::vector<double> &x) { return test::cuboid(x); }

// One convex cell from its vertices and outward face normals: the vertices of face k are the
// points maximising n_k . p, ordered counterclockwise about n_k.
VertexMesh convex_cell(const std::vector<Vec3> &points, const std::vector<Vec3> &normals)
{
  VertexMesh m;
  m.num_vertices = static_cast<int>(points.size());
  std::vector<int> polygons;
  for (const Vec3 &n : normals) {
    double best = -1e300;
    for (const Vec3 &p : points) best = std::max(best, dot(n, p));
    std::vector<int> face;
    Vec3 centre;
    for (int i = 0; i < m.num_vertices; ++i)
      if (dot(n, points[i]) > best - 1e-9) {
        face.push_back(i);
        centre += points[i];
      }
    centre = (1.0 / face.size()) * centre;
    const Vec3 e1 = points[face[0]] - centre, e2 = cross(n, e1);
    std::sort(face.begin(), face.end(), [&](int a, int b) {
      const Vec3 da = points[a] - centre, db = points[b] - centre;
      return std::atan2(dot(da, e2), dot(da, e1)) < std::atan2(dot(db, e2), dot(db, e1));
    });
    polygons.push_back(m.add_polygon(face));
  }
  m.add_cell(polygons, std::vector<std::int8_t>(polygons.size(), 1));
  m.build_incidence();
  return m;
}

std::vector<double> flat(const std::vector<Vec3> &points, double scale)
{
  std::vector<double> x;
  for (const Vec3 &p : points)
    for (int c = 0; c < 3; ++c) x.push_back(scale * p[c]);
  return x;
}

const Box kBox; // L = 32

TEST(TissueMesh, UnitCubeHasAreaSixAndVolumeOne)
{
  std::vector<double> x;
  const VertexMesh m = unit_cube(x);
  EXPECT_EQ(m.validate(), "");
  EXPECT_EQ(m.edges.size(), 12u);
  EXPECT_EQ(std::count(m.exterior.begin(), m.exterior.end(), 1), 6);
  const MeshPositions mp{m, kBox, x.data()};
  for (int p = 0; p < 6; ++p) EXPECT_NEAR(polygon_area(mp, p), 1.0, 1e-15);
  EXPECT_NEAR(cell_area(mp, 0), 6.0, 1e-14);
  EXPECT_NEAR(cell_volume(mp, 0), 1.0, 1e-14);
  EXPECT_NEAR(shape_index(cell_area(mp, 0), cell_volume(mp, 0)), 6.0, 1e-14);
  const Vec3 c = polygon_centroid(mp, 1); // the face z = 1
  EXPECT_NEAR(c.x, 0.5, 1e-15);
  EXPECT_NEAR(c.y, 0.5, 1e-15);
  EXPECT_NEAR(c.z, 1.0, 1e-15);
}

TEST(TissueMesh, CubeAcrossThePeriodicBoundaryKeepsItsVolume)
{
  std::vector<double> x;
  const VertexMesh m = unit_cube(x);
  // Put the cube across x = +-16 and y = +-16 and store every vertex wrapped into [-16, 16).
  for (int v = 0; v < 8; ++v)
    for (int c = 0; c < 2; ++c) {
      double &xc = x[3 * v + c];
      xc += 15.5;
      if (xc >= 16) xc -= 32;
    }
  const MeshPositions mp{m, kBox, x.data()};
  EXPECT_NEAR(cell_volume(mp, 0), 1.0, 1e-13);
  EXPECT_NEAR(cell_area(mp, 0), 6.0, 1e-13);
}

TEST(TissueMesh, RegularTruncatedOctahedronShapeIndex)
{
  // The 24 permutations of (0, +-1, +-2): edge a = sqrt 2, squares normal to the axes,
  // hexagons normal to (+-1, +-1, +-1).
  std::vector<Vec3> points;
  const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (const auto &pm : perms)
    for (int s1 : {-1, 1})
      for (int s2 : {-1, 1}) {
        const double v[3] = {0.0, 1.0 * s1, 2.0 * s2};
        points.push_back({v[pm[0]], v[pm[1]], v[pm[2]]});
      }
  std::vector<Vec3> normals;
  for (int c = 0; c < 3; ++c)
    for (int s : {-1, 1}) {
      Vec3 n;
      n[c] = s;
      normals.push_back(n);
    }
  for (int i = 0; i < 8; ++i) normals.push_back({i & 1 ? 1.0 : -1.0, i & 2 ? 1.0 : -1.0, i & 4 ? 1.0 : -1.0});
  const VertexMesh m = convex_cell(points, normals);
  ASSERT_EQ(m.validate(), "");
  EXPECT_EQ(m.num_vertices, 24);
  EXPECT_EQ(m.edges.size(), 36u);
  int squares = 0, hexagons = 0;
  for (int p = 0; p < m.num_polygons(); ++p) (m.polygon_size(p) == 4 ? squares : hexagons) += 1;
  EXPECT_EQ(squares, 6);
  EXPECT_EQ(hexagons, 8);

  // A = (6 + 12 sqrt 3) a^2, V = 8 sqrt 2 a^3 with a = sqrt 2: V = 32. Scaled to V = 1.
  const double a = std::numbers::sqrt2, v = 8 * std::numbers::sqrt2 * a * a * a;
  EXPECT_NEAR(v, 32.0, 1e-13);
  const std::vector<double> x = flat(points, std::cbrt(1.0 / v));
  const MeshPositions mp{m, kBox, x.data()};
  const double area = cell_area(mp, 0), volume = cell_volume(mp, 0);
  const double expected_s = (6 + 12 * std::numbers::sqrt3) / std::cbrt(128.0); // (8 sqrt 2)^(2/3) = 128^(1/3)
  EXPECT_NEAR(volume, 1.0, 1e-13);
  EXPECT_NEAR(area, expected_s, 1e-13);
  EXPECT_NEAR(shape_index(area, volume), expected_s, 1e-13);
  EXPECT_NEAR(shape_index(area, volume), 5.3147, 5e-5);
}

TEST(TissueMesh, RegularPolygonArea)
{
  // Regular n-gon of circumradius r, tilted out of the coordinate planes and translated:
  // A = (n / 2) r^2 sin(2 pi / n).
  const double r = 0.7;
  const Vec3 e1 = (1.0 / std::sqrt(2.0)) * Vec3{1, 1, 0}, e2 = (1.0 / std::sqrt(6.0)) * Vec3{-1, 1, 2}, origin{3, -2, 5};
  for (int n : {3, 4, 5, 6, 7, 12}) {
    VertexMesh m;
    m.num_vertices = n;
    std::vector<int> loop(n);
    std::vector<double> x;
    for (int k = 0; k < n; ++k) {
      loop[k] = k;
      const double t = 2 * std::numbers::pi * k / n;
      const Vec3 p = origin + r * std::cos(t) * e1 + r * std::sin(t) * e2;
      for (int c = 0; c < 3; ++c) x.push_back(p[c]);
    }
    m.add_polygon(loop);
    const MeshPositions mp{m, kBox, x.data()};
    EXPECT_NEAR(polygon_area(mp, 0), 0.5 * n * r * r * std::sin(2 * std::numbers::pi / n), 1e-14) << n << "-gon";
    const Vec3 c = polygon_centroid(mp, 0);
    EXPECT_NEAR(norm(c - origin), 0.0, 1e-14) << n << "-gon";
  }
}

TEST(TissueMesh, CubeEnergyByHand)
{
  // K_V = 10, K_A = 1, s0 = 5 (A0 = 5), Gamma = 0.7; all six faces exterior. Then the cube of
  // side s = 1.1 centred at the origin: V = s^3 = 1.331, A = 6 s^2 = 7.26,
  //   E_V = 10 (0.331)^2 = 1.09561, E_A = (2.26)^2 = 5.1076, E_G = 0.7 * 7.26 = 5.082.
  std::vector<double> x;
  const VertexMesh m = unit_cube(x);
  const CellVolumeTerm tv(m, 0, 10.0);
  const CellAreaTerm ta(m, 0, 1.0, 5.0);
  const BoundaryTensionTerm tg(m, 0, 0.7);
  // The unit cube itself: E_V = 10 (1 - 1)^2 = 0, E_A = (6 - 5)^2 = 1, E_G = 0.7 * 6 = 4.2.
  EXPECT_NEAR(tv.energy(kBox, x.data()), 0.0, 1e-28);
  EXPECT_NEAR(ta.energy(kBox, x.data()), 1.0, 1e-14);
  EXPECT_NEAR(tg.energy(kBox, x.data()), 4.2, 1e-14);
  const double s = 1.1;
  for (double &v : x) v = s * (v - 0.5);
  EXPECT_NEAR(tv.energy(kBox, x.data()), 1.09561, 1e-13);
  EXPECT_NEAR(ta.energy(kBox, x.data()), 5.1076, 1e-13);
  EXPECT_NEAR(tg.energy(kBox, x.data()), 5.082, 1e-13);
  // Euler's relation for a dilation about the centre: sum_v x_v . g_v = s dE/ds with
  // dE_V/ds = 2 K_V (s^3 - 1) 3 s^2, dE_A/ds = 2 K_A (6 s^2 - 5) 12 s, dE_G/ds = 12 Gamma s.
  const double expected[3] = {s * 2 * 10 * (s * s * s - 1) * 3 * s * s, s * 2 * (6 * s * s - 5) * 12 * s, s * 12 * 0.7 * s};
  const Term *terms[3] = {&tv, &ta, &tg};
  for (int t = 0; t < 3; ++t) {
    std::vector<double> g(x.size(), 0.0);
    terms[t]->energy_gradient(kBox, x.data(), g.data());
    double virial = 0;
    for (std::size_t i = 0; i < x.size(); ++i) virial += x[i] * g[i];
    EXPECT_NEAR(virial, expected[t], 1e-12) << terms[t]->name();
  }
}

TEST(TissueMesh, TermsRejectInvalidParameters)
{
  std::vector<double> x;
  const VertexMesh m = unit_cube(x);
  auto message = [](auto &&make) {
    try {
      make();
    } catch (const InputError &e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message([&] { CellVolumeTerm(m, 0, -1.0); }).find("K_V"), std::string::npos);
  EXPECT_NE(message([&] { CellAreaTerm(m, 0, -1.0, 5.0); }).find("K_A"), std::string::npos);
  EXPECT_NE(message([&] { CellAreaTerm(m, 0, 1.0, -5.0); }).find("s0"), std::string::npos);
  EXPECT_NE(message([&] { CellVolumeTerm(m, 0, 1.0, 0.0); }).find("V0"), std::string::npos);
  EXPECT_NE(message([&] { BoundaryTensionTerm(m, 0, -0.1); }).find("Gamma"), std::string::npos);
}

// ---------------------------------------------------------------------------------------------
// validate() and validate_near() on generated meshes and on broken copies.

VertexMesh small_spheroid() { return build_voronoi_tissue(kBox, {{{0, 0, 0}, 2.5}}, 5).mesh; }

// The mesh with the polygon at entry `entry` of the cell lists removed from its cell.
VertexMesh without_cell_entry(const VertexMesh &m, int entry)
{
  VertexMesh b = m;
  b.cell_polygons.erase(b.cell_polygons.begin() + entry);
  b.cell_signs.erase(b.cell_signs.begin() + entry);
  for (std::size_t c = 1; c < b.cell_offsets.size(); ++c)
    if (b.cell_offsets[c] > entry) --b.cell_offsets[c];
  b.build_incidence();
  return b;
}

// Entry of the cell lists of an interior polygon (in its first cell).
int interior_entry(const VertexMesh &m)
{
  for (int i = 0; i < static_cast<int>(m.cell_polygons.size()); ++i)
    if (!m.exterior[m.cell_polygons[i]]) return i;
  return -1;
}

TEST(TissueMesh, ValidateAcceptsGeneratedMeshes)
{
  const VertexMesh m = small_spheroid();
  ASSERT_GT(m.num_cells(), 30);
  EXPECT_EQ(m.validate(), "");
}

// The derived edge arrays against an independent derivation: every side's sorted vertex pair
// collected in a std::set (sorted, without repeats) and each side looked up in it.
TEST(TissueMesh, EdgeListIsTheSortedSetOfSides)
{
  Box box;
  box.L = 6;
  box.periodic_z = true;
  for (const VertexMesh &m : {small_spheroid(), build_periodic_bulk_tissue(box, 3).mesh}) {
    std::set<std::array<int, 2>> sides;
    auto side = [&](int p, int k) {
      const int *loop = m.polygon_loop(p), n = m.polygon_size(p);
      const int a = loop[k], b = loop[(k + 1) % n];
      return std::array<int, 2>{std::min(a, b), std::max(a, b)};
    };
    for (int p = 0; p < m.num_polygons(); ++p)
      for (int k = 0; k < m.polygon_size(p); ++k) sides.insert(side(p, k));
    const std::vector<std::array<int, 2>> expected(sides.begin(), sides.end());
    ASSERT_EQ(m.edges, expected);
    for (int p = 0; p < m.num_polygons(); ++p)
      for (int k = 0; k < m.polygon_size(p); ++k)
        ASSERT_EQ(m.polygon_edges[m.polygon_offsets[p] + k], std::lower_bound(expected.begin(), expected.end(), side(p, k)) - expected.begin());
  }
}

TEST(TissueMesh, ValidateCatchesBrokenMeshes)
{
  const VertexMesh m = small_spheroid();
  const int entry = interior_entry(m);
  ASSERT_GE(entry, 0);
  const int polygon = m.cell_polygons[entry];
  const std::vector<int> loop(m.polygon_loop(polygon), m.polygon_loop(polygon) + m.polygon_size(polygon));
  // The whole-mesh check and the local one around the broken polygon find the same problem.
  auto expect_caught = [](const VertexMesh &broken, const std::vector<int> &near, const char *fragment) {
    EXPECT_NE(broken.validate().find(fragment), std::string::npos) << broken.validate();
    EXPECT_NE(broken.validate_near(near).find(fragment), std::string::npos) << broken.validate_near(near);
  };
  EXPECT_EQ(m.validate_near(loop), "");

  // A polygon removed from a cell: that cell's surface is open.
  expect_caught(without_cell_entry(m, entry), loop, "open surface");
  // An exterior polygon removed from its only cell: it belongs to no cell.
  int ext_entry = 0;
  while (!m.exterior[m.cell_polygons[ext_entry]]) ++ext_entry;
  const int ext = m.cell_polygons[ext_entry];
  expect_caught(without_cell_entry(m, ext_entry), std::vector<int>(m.polygon_loop(ext), m.polygon_loop(ext) + m.polygon_size(ext)),
                "belongs to no cell");

  // A flipped orientation sign: both cells see the polygon the same way.
  VertexMesh flipped = m;
  flipped.cell_signs[entry] = static_cast<std::int8_t>(-flipped.cell_signs[entry]);
  expect_caught(flipped, loop, "same orientation");

  // A reversed loop: its neighbours in each cell traverse shared edges in the same direction.
  VertexMesh reversed = m;
  std::reverse(reversed.polygon_vertices.begin() + m.polygon_offsets[polygon],
               reversed.polygon_vertices.begin() + m.polygon_offsets[polygon + 1]);
  reversed.build_incidence();
  expect_caught(reversed, loop, "same direction");

  // A duplicated polygon (a second copy in the first cell).
  VertexMesh duplicated = m;
  duplicated.add_polygon(loop);
  duplicated.add_cell({duplicated.num_polygons() - 1}, {1});
  duplicated.build_incidence();
  expect_caught(duplicated, loop, "same vertices");

  // Derived arrays not rebuilt after an edit.
  VertexMesh stale = m;
  stale.add_polygon({0, 1, 2});
  EXPECT_NE(stale.validate().find("build_incidence"), std::string::npos) << stale.validate();
}

} // namespace
