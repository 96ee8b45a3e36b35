// Vertex-model terms on irregular cells (a randomly perturbed Voronoi spheroid, non-planar
// polygons): gradients and assembled Hessians against central differences, also with the
// spheroid across the periodic x boundary and its vertices stored wrapped; in-place Hessian
// re-assembly. (Timing is in the tissue benchmark, never in a test.)
#include <gtest/gtest.h>
#include <petscmat.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <vector>

#include "core/rng.hpp"
#include "term_checks.hpp"
#include "energy/energy.hpp"
#include "tissue/cell_loops.hpp"
#include "tissue/fan_area_batch.hpp"
#include "tissue/fan_kernels.hpp"
#include "tissue/mesh_geometry.hpp"
#include "tissue/vertex_terms.hpp"
#include "tissue/voronoi_tissue.hpp"

namespace {

using namespace sf;
using namespace sf::test;

const Box kBox; // L = 32

// Parameters chosen so that V - V0 and A - A0 are O(1): the (Q - Q0) hess Q parts of the
// Hessian are then as visible in the checks as the grad Q grad Q^T parts.
const double kKv = 10, kKa = 1, kS0 = 3, kV0 = 0.5, kGamma = 1;

struct Tissue {
  VertexMesh mesh;
  std::vector<double> x;
};

// R = 2 spheroid at `centre`, every vertex coordinate displaced uniformly in [-0.03, 0.03]
// (polygons become non-planar); with `wrap`, x and y are stored wrapped into [-L/2, L/2).
Tissue perturbed_spheroid(Vec3 centre, bool wrap, std::uint64_t seed)
{
  VoronoiTissue t = build_voronoi_tissue(kBox, {{centre, 2.0}}, seed);
  Rng rng(seed, 77);
  for (double &v : t.positions) v += rng.uniform(-0.03, 0.03);
  if (wrap)
    for (std::size_t i = 0; i < t.positions.size(); ++i)
      if (i % 3 != 2) t.positions[i] -= kBox.L * std::floor(t.positions[i] / kBox.L + 0.5);
  return {std::move(t.mesh), std::move(t.positions)};
}

// Number of cells with two vertices whose stored x differ by more than L/2.
int cells_across_boundary(const Tissue &t)
{
  int count = 0;
  for (int c = 0; c < t.mesh.num_cells(); ++c) {
    double lo = 1e300, hi = -1e300;
    for (int i = t.mesh.cell_offsets[c]; i < t.mesh.cell_offsets[c + 1]; ++i) {
      const int p = t.mesh.cell_polygons[i];
      for (int k = 0; k < t.mesh.polygon_size(p); ++k) {
        const double xv = t.x[3 * t.mesh.polygon_loop(p)[k]];
        lo = std::min(lo, xv);
        hi = std::max(hi, xv);
      }
    }
    count += hi - lo > 0.5 * kBox.L;
  }
  return count;
}

std::vector<std::unique_ptr<Term>> vertex_terms(const VertexMesh &m, int which)
{
  std::vector<std::unique_ptr<Term>> terms;
  if (which == 0) terms.push_back(std::make_unique<CellVolumeTerm>(m, 0, kKv, kV0));
  if (which == 1) terms.push_back(std::make_unique<CellAreaTerm>(m, 0, kKa, kS0, kV0));
  if (which == 2) terms.push_back(std::make_unique<BoundaryTensionTerm>(m, 0, kGamma));
  if (which == 3) append_vertex_model_terms(terms, m, 0, {kKv, kKa, kS0, kGamma, kV0});
  return terms;
}

// Hessian checks at two configurations of one topology: the second assembly takes the
// in-place path, which also verifies that the blocks come in the same order.
PetscErrorCode run_hessian_checks(const Box &box, const VertexMesh &m, int which, const std::vector<double> &x1,
                                  const std::vector<double> &x2, HessianCheck out[2], double h = 1e-6)
{
  const int n = m.num_vertices;
  Energy energy(box, vertex_terms(m, which), make_dof_layout(std::vector<std::uint8_t>(n, 0), std::vector<std::uint8_t>(n, 1)),
                x1);
  Mat H;
  PetscFunctionBeginUser;
  PetscCall(energy.create_hessian(&H));
  PetscCall(check_hessian(energy, H, x1, h, &out[0]));
  PetscCall(check_hessian(energy, H, x2, h, &out[1]));
  PetscCall(MatDestroy(&H));
  PetscFunctionReturn(0);
}

const char *kTermNames[4] = {"CellVolume", "CellArea", "BoundaryTension", "all three (fused)"};

class TissueTerms : public ::testing::TestWithParam<bool> {}; // parameter: across the boundary

TEST_P(TissueTerms, GradientsMatchFiniteDifferences)
{
  const bool across = GetParam();
  const Tissue t = perturbed_spheroid(across ? Vec3{16, 0, 0} : Vec3{0.3, -0.2, 0.1}, across, 21);
  ASSERT_EQ(t.mesh.validate(), "");
  if (across) {
    EXPECT_GT(cells_across_boundary(t), 5);
  }
  for (int which = 0; which < 4; ++which) {
    const double err = gradient_error(kBox, vertex_terms(t.mesh, which), t.x, 1e-6);
    std::cout << (across ? "across boundary, " : "") << kTermNames[which] << ": gradient FD error " << err << "\n";
    EXPECT_LT(err, 1e-6) << kTermNames[which];
  }
}

TEST_P(TissueTerms, HessianMatchesFiniteDifferencesAndReassemblesInPlace)
{
  const bool across = GetParam();
  const Vec3 centre = across ? Vec3{16, 0, 0} : Vec3{0.3, -0.2, 0.1};
  const Tissue t1 = perturbed_spheroid(centre, across, 31);
  Tissue t2 = t1;
  Rng rng(32, 77);
  for (double &v : t2.x) v += rng.uniform(-0.01, 0.01);
  for (int which = 0; which < 4; ++which) {
    HessianCheck c[2];
    ASSERT_EQ(run_hessian_checks(kBox, t1.mesh, which, t1.x, t2.x, c), 0);
    for (int k = 0; k < 2; ++k) {
      std::cout << (across ? "across boundary, " : "") << kTermNames[which] << ", assembly " << k + 1
                << ": Hessian FD error " << c[k].rel_fd << ", asymmetry " << c[k].asym << "\n";
      EXPECT_LT(c[k].rel_fd, 1e-6) << kTermNames[which];
      EXPECT_GE(c[k].rel_fd, 0.0) << kTermNames[which];
      EXPECT_EQ(c[k].asym, 0.0) << kTermNames[which];
      EXPECT_EQ(c[k].mallocs, 0.0) << kTermNames[which];
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Tissue, TissueTerms, ::testing::Bool());

TEST(TissueTermsPeriodic, WrappedStorageGivesTheSameEnergyAndGradient)
{
  const Tissue whole = perturbed_spheroid({16, 0, 0}, false, 41);
  const Tissue wrapped = perturbed_spheroid({16, 0, 0}, true, 41);
  ASSERT_GT(cells_across_boundary(wrapped), 5);
  const auto terms = vertex_terms(whole.mesh, 3);
  for (const auto &term : terms) {
    const double e = term->energy(kBox, whole.x.data());
    EXPECT_NEAR(term->energy(kBox, wrapped.x.data()), e, 1e-12 * e) << term->name();
  }
  const std::vector<double> g = gradient(kBox, terms, whole.x), gw = gradient(kBox, terms, wrapped.x);
  double gmax = 0;
  for (double v : g) gmax = std::max(gmax, std::fabs(v));
  for (std::size_t i = 0; i < g.size(); ++i) EXPECT_NEAR(gw[i], g[i], 1e-11 * gmax) << "entry " << i;
  // Cell volumes measured directly agree too.
  const MeshPositions a{whole.mesh, kBox, whole.x.data()}, b{wrapped.mesh, kBox, wrapped.x.data()};
  for (int c = 0; c < whole.mesh.num_cells(); ++c) EXPECT_NEAR(cell_volume(b, c), cell_volume(a, c), 1e-12);
}

// A bulk tissue periodic in x, y and z (cells cut by every face of the box), perturbed: the
// volume and area terms' gradients and Hessians against central differences.
TEST(TissueTermsPeriodic, BulkTissueAcrossAllThreeBoundaries)
{
  Box box;
  box.L = 5;
  box.periodic_z = true;
  VoronoiTissue t = build_periodic_bulk_tissue(box, 61);
  Rng rng(61, 77);
  for (double &v : t.positions) v += rng.uniform(-0.03, 0.03);
  std::vector<double> x2 = t.positions;
  for (double &v : x2) v += rng.uniform(-0.01, 0.01);
  for (int which = 0; which < 2; ++which) {
    const double err = gradient_error(box, vertex_terms(t.mesh, which), t.positions, 1e-6);
    std::cout << "periodic bulk, " << kTermNames[which] << ": gradient FD error " << err << "\n";
    EXPECT_LT(err, 1e-6) << kTermNames[which];
    // A nearly degenerate fan triangle of this tissue makes the central-difference truncation
    // error of the area Hessian 2e-6 at h = 1e-6; it falls as h^2 (2e-4 at 1e-5, 2e-8 at 1e-7).
    HessianCheck c[2];
    ASSERT_EQ(run_hessian_checks(box, t.mesh, which, t.positions, x2, c, 1e-7), 0);
    for (int k = 0; k < 2; ++k) {
      std::cout << "periodic bulk, " << kTermNames[which] << ", assembly " << k + 1 << ": Hessian FD error " << c[k].rel_fd << "\n";
      EXPECT_LT(c[k].rel_fd, 1e-6) << kTermNames[which];
      EXPECT_GE(c[k].rel_fd, 0.0) << kTermNames[which];
      EXPECT_EQ(c[k].asym, 0.0) << kTermNames[which];
    }
  }
}

TEST(TissueTermsPeriodic, TermEnergiesEqualSumsOfMeasuredCells)
{
  // The terms visit polygons once (volume through vertex means and vector areas); the
  // measurement functions sum fan triangles cell by cell: the two must agree.
  const Tissue t = perturbed_spheroid({16, 0, 0}, true, 51);
  const MeshPositions mp{t.mesh, kBox, t.x.data()};
  const double a0 = kS0 * std::cbrt(kV0 * kV0);
  double ev = 0, ea = 0, eg = 0;
  for (int c = 0; c < t.mesh.num_cells(); ++c) {
    ev += kKv * (cell_volume(mp, c) - kV0) * (cell_volume(mp, c) - kV0);
    ea += kKa * (cell_area(mp, c) - a0) * (cell_area(mp, c) - a0);
  }
  for (int p = 0; p < t.mesh.num_polygons(); ++p)
    if (t.mesh.exterior[p]) eg += kGamma * polygon_area(mp, p);
  const auto fused = vertex_terms(t.mesh, 3);
  std::vector<PartEnergy> parts;
  fused[0]->part_energies(kBox, t.x.data(), parts);
  ASSERT_EQ(parts.size(), 3u);
  const double expected[3] = {ev, ea, eg};
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(parts[k].name, kTermNames[k]);
    EXPECT_NEAR(parts[k].energy, expected[k], 1e-12 * expected[k]) << kTermNames[k];
    EXPECT_NEAR(vertex_terms(t.mesh, k)[0]->energy(kBox, t.x.data()), expected[k], 1e-12 * expected[k]) << kTermNames[k];
  }
  EXPECT_NEAR(fused[0]->energy(kBox, t.x.data()), ev + ea + eg, 1e-12 * (ev + ea + eg));
}

// The fused sweep's energy and gradient are the sums of the three single-part evaluations (one
// polygon pass and one scatter instead of three): equal to rounding, across the boundary.
TEST(TissueTermsPeriodic, FusedTermIsTheSumOfItsParts)
{
  const Tissue t = perturbed_spheroid({16, 0, 0}, true, 53);
  std::vector<std::unique_ptr<Term>> separate;
  for (int which = 0; which < 3; ++which) separate.push_back(std::move(vertex_terms(t.mesh, which)[0]));
  const auto fused = vertex_terms(t.mesh, 3);
  const std::vector<double> g = gradient(kBox, separate, t.x), gf = gradient(kBox, fused, t.x);
  double gmax = 0, e = 0, ef = 0;
  for (double v : g) gmax = std::max(gmax, std::fabs(v));
  for (std::size_t i = 0; i < g.size(); ++i) EXPECT_NEAR(gf[i], g[i], 1e-14 * gmax) << "entry " << i;
  std::vector<double> scratch(t.x.size(), 0.0);
  for (const auto &term : separate) e += term->energy_gradient(kBox, t.x.data(), scratch.data());
  ef = fused[0]->energy_gradient(kBox, t.x.data(), scratch.data());
  EXPECT_NEAR(ef, e, 1e-14 * e);
}

} // namespace

namespace {

// A unit square whose second vertex is doubled: the fan triangle (c, u1, u2) has zero area,
// a kink of the area. Area, gradient and Hessian stay finite (zero subgradient there); the
// area is still the square's (a fan from an interior point of a planar convex polygon), and
// the gradient and Hessian kernels agree.
TEST(FanKernels, CoincidentVerticesGiveFiniteAreaDerivatives)
{
  const Vec3 doubled[5] = {{0, 0, 0}, {1, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  std::vector<double> x;
  for (const Vec3 &v : doubled) x.insert(x.end(), {v.x, v.y, v.z});
  Vec3 grad[5];
  double area = 0;
  const FanAreaBatch batch({0, 5}, {0, 1, 2, 3, 4});
  batch.evaluate(kBox, x.data(), &area);
  batch.area_gradient(grad);
  EXPECT_NEAR(area, 1.0, 1e-15);
  for (const Vec3 &g : grad)
    for (int c = 0; c < 3; ++c) EXPECT_TRUE(std::isfinite(g[c]));
  std::vector<double> hess(9 * 25);
  Vec3 hgrad[5];
  EXPECT_NEAR(fan_area_hessian(5, doubled, hgrad, hess.data()), 1.0, 1e-15);
  for (double h : hess) EXPECT_TRUE(std::isfinite(h));
  for (int k = 0; k < 5; ++k)
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(hgrad[k][c], grad[k][c], 1e-14);
}

// One batch of 490 non-planar polygons of 3 to 9 vertices, 70 of each size in vertex-count
// order (so each size fills one block of lanes and part of a second): each polygon's area is
// exactly fan_area's of its vertices relative to the first one (same operations in the same
// order), its gradient is the Hessian kernel's (independent per-triangle derivation), and
// polygons in one block, or in different blocks, do not see each other.
TEST(FanKernels, BatchOfPolygonsMatchesThePerPolygonKernels)
{
  Rng rng(7, 0);
  std::vector<int> offsets{0};
  std::vector<Vec3> u;
  for (int m = 0; m < 490; ++m) {
    const int n = 3 + m / 70;
    for (int k = 0; k < n; ++k) {
      const double phi = 2 * M_PI * k / n;
      u.push_back({std::cos(phi) + 0.2 * rng.uniform(), std::sin(phi) + 0.2 * rng.uniform(), 0.3 * rng.uniform()});
    }
    offsets.push_back(static_cast<int>(u.size()));
  }
  const int polygons = static_cast<int>(offsets.size()) - 1;
  std::vector<double> area(polygons);
  std::vector<Vec3> grad(u.size());
  std::vector<int> nodes(u.size());
  std::vector<double> x;
  for (std::size_t j = 0; j < u.size(); ++j) {
    nodes[j] = static_cast<int>(j);
    x.insert(x.end(), {u[j].x, u[j].y, u[j].z});
  }
  const FanAreaBatch batch(offsets, nodes);
  batch.evaluate(kBox, x.data(), area.data());
  batch.area_gradient(grad.data());
  for (int p = 0; p < polygons; ++p) {
    const int n = offsets[p + 1] - offsets[p];
    std::vector<Vec3> up(n); // relative to the first vertex, as the batch unwraps
    for (int k = 0; k < n; ++k) up[k] = u[offsets[p] + k] - u[offsets[p]];
    EXPECT_EQ(area[p], fan_area(n, up.data())) << "polygon " << p;
    std::vector<Vec3> hgrad(n);
    std::vector<double> hess(9 * n * n);
    fan_area_hessian(n, up.data(), hgrad.data(), hess.data());
    for (int k = 0; k < n; ++k)
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(grad[offsets[p] + k][c], hgrad[k][c], 1e-14) << "polygon " << p;
  }
}

// The batch takes polygons by vertex count: by_vertex_count renumbers them stably, each face
// naming its polygon's new number with the loop unchanged, and the batch refuses any other order.
TEST(FanKernels, PolygonsComeToTheBatchByVertexCount)
{
  PolygonGroups g;
  g.loop_offsets = {0, 4, 7, 12, 15};
  g.loop_nodes = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14}; // sizes 4, 3, 5, 3
  g.group_offsets = {0, 3, 4};
  g.faces = {0, 2, 3, 1};
  g.signs = {1, -1, 1, 1};
  EXPECT_THROW(FanAreaBatch(g.loop_offsets, g.loop_nodes), std::logic_error);
  std::vector<int> renumbered;
  const PolygonGroups sorted = by_vertex_count(g, renumbered);
  EXPECT_EQ(renumbered, (std::vector<int>{2, 0, 3, 1}));
  EXPECT_EQ(sorted.loop_offsets, (std::vector<int>{0, 3, 6, 10, 15}));
  EXPECT_EQ(sorted.loop_nodes, (std::vector<int>{4, 5, 6, 12, 13, 14, 0, 1, 2, 3, 7, 8, 9, 10, 11}));
  EXPECT_EQ(sorted.faces, (std::vector<int>{2, 3, 1, 0}));
  EXPECT_EQ(sorted.signs, g.signs);
  EXPECT_EQ(sorted.group_offsets, g.group_offsets);
  EXPECT_NO_THROW(FanAreaBatch(sorted.loop_offsets, sorted.loop_nodes));
}

// The batch's cell sides are the scalar loop's (c_p - r with Box::delta from the polygon's first
// vertex, then s (o . S_p)) bit for bit, across the periodic boundaries, on this process's
// instruction set; a side's results land in its slot only.
TEST(FanKernels, CellSidesAreTheScalarLoop)
{
  Rng rng(11, 0);
  std::vector<int> offsets{0}, nodes;
  std::vector<double> x;
  for (int m = 0; m < 150; ++m) { // 50 each of 4, 5 and 6 vertices, anywhere in the box
    const int n = 4 + m / 50;
    const Vec3 centre{kBox.L * (rng.uniform() - 0.5), kBox.L * (rng.uniform() - 0.5), 2 * rng.uniform()};
    for (int k = 0; k < n; ++k) {
      const double phi = 2 * M_PI * k / n;
      Vec3 v = centre + Vec3{0.7 * std::cos(phi), 0.7 * std::sin(phi), 0.2 * rng.uniform()};
      for (int c = 0; c < 2; ++c) v[c] -= kBox.L * std::floor(v[c] / kBox.L + 0.5); // stored wrapped
      nodes.push_back(static_cast<int>(x.size() / 3));
      x.insert(x.end(), {v.x, v.y, v.z});
    }
    offsets.push_back(static_cast<int>(nodes.size()));
  }
  const int polygons = static_cast<int>(offsets.size()) - 1, count = static_cast<int>(x.size() / 3);
  FanAreaBatch::Sides sides;
  for (int k = 0; k < 2; ++k)
    for (int p = 0; p < polygons; ++p) {
      sides.reference[k].push_back(static_cast<int>(rng.uniform() * count));
      sides.slot[k].push_back(2 * p + k);
      sides.sign[k].push_back(k ? -1.0 : 1.0);
    }
  std::vector<double> area(polygons), term(2 * polygons);
  std::vector<Vec3> mean(polygons), vector_area(polygons), offset(2 * polygons);
  const FanAreaBatch batch(offsets, nodes);
  batch.evaluate(kBox, x.data(), area.data(), mean.data(), vector_area.data(), &sides, offset.data(), term.data());
  int wrapped = 0;
  for (int p = 0; p < polygons; ++p)
    for (int k = 0; k < 2; ++k) {
      const Vec3 r = load(x.data(), sides.reference[k][p]), f = load(x.data(), nodes[offsets[p]]);
      const Vec3 o = kBox.delta(r, f) + mean[p];
      wrapped += kBox.delta(r, f).x != (f - r).x;
      const int slot = 2 * p + k;
      for (int c = 0; c < 3; ++c) EXPECT_EQ(offset[slot][c], o[c]) << "polygon " << p << " side " << k;
      EXPECT_EQ(term[slot], sides.sign[k][p] * dot(o, vector_area[p])) << "polygon " << p << " side " << k;
    }
  EXPECT_GT(wrapped, polygons / 5) << "the sides must cross the periodic boundary";
}

} // namespace
