// Cell observables: the stress tensor of a cuboid cell by hand, the virial identity
// sum_j V_j sigma_j = sum_i x_i (x) dE/dx_i on a perturbed Voronoi spheroid, the shape
// anisotropy of cuboids, closed-form eigenvalues, and layers by peeling.
#include <gtest/gtest.h>

#include <cmath>

#include "core/rng.hpp"
#include "tissue/cell_observables.hpp"
#include "tissue/vertex_terms.hpp"
#include "tissue/voronoi_tissue.hpp"
#include "tissue_fixtures.hpp"

namespace {

using namespace sf;

const Box kBox; // L = 32

TEST(CellObservables, EigenvaluesOfKnownTensors)
{
  // diag(3, 1, 2) rotated by 45 degrees about z: [[2, 1, 0], [1, 2, 0], [0, 0, 2]].
  const auto l = sym3_eigenvalues({2, 1, 0, 1, 2, 0, 0, 0, 2});
  EXPECT_NEAR(l[0], 1.0, 1e-14);
  EXPECT_NEAR(l[1], 2.0, 1e-14);
  EXPECT_NEAR(l[2], 3.0, 1e-14);
  // [[4, 1, 2], [1, 5, 3], [2, 3, 6]]: trace 15, and the product of eigenvalues is
  // det = 4 (30 - 9) - 1 (6 - 6) + 2 (3 - 10) = 70.
  const auto m = sym3_eigenvalues({4, 1, 2, 1, 5, 3, 2, 3, 6});
  EXPECT_NEAR(m[0] + m[1] + m[2], 15.0, 1e-12);
  EXPECT_NEAR(m[0] * m[1] * m[2], 70.0, 1e-11);
  EXPECT_LE(m[0], m[1]);
  EXPECT_LE(m[1], m[2]);
}

TEST(CellObservables, CuboidStressByHand)
{
  // Box a x b x c, one cell, all faces exterior: V = abc, A = 2(ab + bc + ca). A face of area
  // A_f with normal n contributes T A_f (I - n n^T): the xx entry collects the faces normal to
  // y and z, 2(ac + ab). So sigma_xx = P + T 2(ab + ac) / V with P = 2 K_V (V - 1) and
  // T = 2 K_A (A - A0) + Gamma.
  std::vector<double> x;
  const double a = 1.2, b = 0.9, c = 1.1;
  const VertexMesh mesh = test::cuboid(x, {a, b, c});
  const CellMechanics mech{10.0, 1.0, 5.4, 0.7, 1.0};
  double v, area;
  const Sym3 s = cell_stress({mesh, kBox, x.data(), 0}, 0, mech, &v, &area);
  const double V = a * b * c, A = 2 * (a * b + b * c + c * a);
  EXPECT_NEAR(v, V, 1e-14);
  EXPECT_NEAR(area, A, 1e-14);
  const double P = 2 * 10.0 * (V - 1.0), T = 2 * 1.0 * (A - 5.4) + 0.7;
  EXPECT_NEAR(s[0], P + T * 2 * (a * b + a * c) / V, 1e-12);
  EXPECT_NEAR(s[4], P + T * 2 * (a * b + b * c) / V, 1e-12);
  EXPECT_NEAR(s[8], P + T * 2 * (a * c + b * c) / V, 1e-12);
  for (int off : {1, 2, 3, 5, 6, 7}) EXPECT_NEAR(s[off], 0.0, 1e-12);
  // T > 0 and ac > bc (a > b): sigma_xx (ab + ac) is the largest, sigma_yy (ab + bc) the smallest.
  ASSERT_GT(T, 0);
  EXPECT_NEAR(maximum_shear_stress(s), 0.5 * T * 2 * ((a * b + a * c) - (a * b + b * c)) / V, 1e-12);
}

TEST(CellObservables, VirialIdentityOnAPerturbedSpheroid)
{
  VoronoiTissue t = build_voronoi_tissue(kBox, {{{15.0, 0.0, 0.0}, 2.5}}, 11); // crosses x = 16
  Rng rng(5, 99);
  for (double &q : t.positions) q += rng.uniform(-0.05, 0.05);
  for (std::size_t i = 0; i < t.positions.size(); i += 3)
    if (t.positions[i] >= 16.0) t.positions[i] -= 32.0; // stored wrapped, as a run stores them
  const CellMechanics mech{10.0, 1.0, 5.8, 1.0, 1.0};
  const CellVolumeTerm volume(t.mesh, 0, mech.k_v, mech.v0);
  const CellAreaTerm area(t.mesh, 0, mech.k_a, mech.s0, mech.v0);
  const BoundaryTensionTerm tension(t.mesh, 0, mech.gamma);
  std::vector<double> g(t.positions.size(), 0.0);
  for (const Term *term : {static_cast<const Term *>(&volume), static_cast<const Term *>(&area),
                           static_cast<const Term *>(&tension)})
    term->energy_gradient(kBox, t.positions.data(), g.data());

  // The virial needs one unwrapped copy of the spheroid: positions next to the first vertex.
  const Vec3 ref = load(t.positions.data(), 0);
  Sym3 virial{}, cells{};
  for (int i = 0; i < t.mesh.num_vertices; ++i)
    add_outer(virial, 1.0, ref + kBox.delta(ref, load(t.positions.data(), i)), load(g.data(), i));
  const CellTable table = measure_cells({t.mesh, kBox, t.positions.data(), 0}, mech);
  double scale = 0;
  for (int c = 0; c < t.mesh.num_cells(); ++c)
    for (int k = 0; k < 9; ++k) {
      cells[k] += table.volume[c] * table.stress[c][k];
      scale = std::max(scale, std::fabs(table.volume[c] * table.stress[c][k]));
    }
  for (int k = 0; k < 9; ++k) EXPECT_NEAR(cells[k], virial[k], 1e-10 * scale) << "entry " << k;
  for (auto [k, kt] : {std::pair{1, 3}, {2, 6}, {5, 7}}) EXPECT_NEAR(virial[k], virial[kt], 1e-10 * scale) << "not symmetric";
}

TEST(CellObservables, AnisotropyOfCuboids)
{
  // Vertices (+-1/2, +-1/2, +-c/2) and face centres: l1 = l2 = 10/56 and l3 = 10 c^2 / 56, so
  // Delta = (l3 - l1)^2 / (2 l1 + l3)^2 = (c^2 - 1)^2 / (c^2 + 2)^2; 0 for the cube.
  for (double c : {1.0, 1.5, 0.6}) {
    std::vector<double> x;
    const VertexMesh mesh = test::cuboid(x, {1, 1, c});
    const Sym3 s = cell_shape_tensor({mesh, kBox, x.data(), 0}, 0);
    EXPECT_NEAR(s[0], 10.0 / 56.0, 1e-14);
    EXPECT_NEAR(s[8], 10.0 * c * c / 56.0, 1e-14);
    const double expected = (c * c - 1) * (c * c - 1) / ((c * c + 2) * (c * c + 2));
    EXPECT_NEAR(shape_anisotropy(s), expected, 1e-13) << "c = " << c;
  }
}

TEST(CellObservables, LayersPeelShellByShell)
{
  const VoronoiTissue t = build_voronoi_tissue(kBox, {{{0, 0, 0}, 4.77}}, 3);
  const std::vector<int> layer = cell_layers(t.mesh);
  const VertexMesh &m = t.mesh;
  int deepest = 0;
  for (int c = 0; c < m.num_cells(); ++c) {
    bool on_surface = false;
    int outermost_neighbour = 1 << 30;
    for (int f = m.cell_offsets[c]; f < m.cell_offsets[c + 1]; ++f) {
      const int p = m.cell_polygons[f];
      if (m.exterior[p]) on_surface = true;
      const int other = m.polygon_cells[p][0] == c ? m.polygon_cells[p][1] : m.polygon_cells[p][0];
      if (other >= 0) outermost_neighbour = std::min(outermost_neighbour, layer[other]);
    }
    ASSERT_GE(layer[c], 1);
    // Layer 1 is exactly the surface; deeper cells sit one layer inside their outermost neighbour.
    EXPECT_EQ(layer[c] == 1, on_surface);
    if (!on_surface) EXPECT_EQ(layer[c], outermost_neighbour + 1);
    deepest = std::max(deepest, layer[c]);
  }
  EXPECT_GE(deepest, 3) << "an R = 4.77 spheroid (~455 cells) has at least three shells";
}

} // namespace
