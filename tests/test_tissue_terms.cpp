// Vertex-model terms on irregular cells (a randomly perturbed Voronoi spheroid, non-planar
// polygons): gradients and assembled Hessians against central differences, also with the
// spheroid across the periodic x boundary and its vertices stored wrapped; in-place Hessian
// re-assembly; the energy+gradient time of an R = 4.77 spheroid.
#include <gtest/gtest.h>
#include <petscmat.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>
#include <vector>

#include "core/rng.hpp"
#include "energy/energy.hpp"
#include "tissue/mesh_geometry.hpp"
#include "tissue/vertex_terms.hpp"
#include "tissue/voronoi_tissue.hpp"

namespace {

using namespace sf;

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
  if (which == 0 || which == 3) terms.push_back(std::make_unique<CellVolumeTerm>(m, 0, kKv, kV0));
  if (which == 1 || which == 3) terms.push_back(std::make_unique<CellAreaTerm>(m, 0, kKa, kS0, kV0));
  if (which == 2 || which == 3) terms.push_back(std::make_unique<BoundaryTensionTerm>(m, 0, kGamma));
  return terms;
}

// Gradient of a sum of terms (node-indexed).
std::vector<double> gradient(const std::vector<std::unique_ptr<Term>> &terms, const std::vector<double> &x)
{
  std::vector<double> g(x.size(), 0.0);
  for (const auto &t : terms) t->energy_gradient(kBox, x.data(), g.data());
  return g;
}

// ||g_fd - g|| / ||g|| by central differences of the energy over every coordinate.
double gradient_error(const std::vector<std::unique_ptr<Term>> &terms, std::vector<double> x, double h)
{
  const std::vector<double> g = gradient(terms, x);
  auto energy = [&] {
    double e = 0;
    for (const auto &t : terms) e += t->energy(kBox, x.data());
    return e;
  };
  double num = 0, den = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double xi = x[i];
    x[i] = xi + h;
    const double ep = energy(), sp = x[i];
    x[i] = xi - h;
    const double em = energy(), sm = x[i];
    x[i] = xi;
    const double fd = (ep - em) / (sp - sm);
    num += (fd - g[i]) * (fd - g[i]);
    den += g[i] * g[i];
  }
  return std::sqrt(num / den);
}

struct HessianCheck {
  double rel_fd = -1; // ||H - H_fd||_F / ||H||_F
  double asym = -1;   // max |H_ij - H_ji| / max |H_ij|
  double mallocs = -1;
};

// Assembles the Hessian of `energy` (every node a DOF, in node order) at x into H and compares
// each column with central differences of the analytic gradient.
PetscErrorCode check_hessian(Energy &energy, Mat H, const std::vector<double> &x, double h, HessianCheck *out)
{
  Vec X;
  PetscFunctionBeginUser;
  energy.positions() = x;
  PetscCall(energy.create_vector(&X));
  PetscCall(energy.gather(X));
  PetscCall(energy.hessian(X, H));
  PetscCall(VecDestroy(&X));
  MatInfo info;
  PetscCall(MatGetInfo(H, MAT_LOCAL, &info));
  out->mallocs = info.mallocs;
  Mat D;
  PetscCall(MatConvert(H, MATSEQDENSE, MAT_INITIAL_MATRIX, &D));
  PetscInt n, lda;
  PetscCall(MatGetSize(D, &n, nullptr));
  PetscCall(MatDenseGetLDA(D, &lda));
  const PetscScalar *a;
  PetscCall(MatDenseGetArrayRead(D, &a)); // column-major
  std::vector<double> xs = x;
  double num = 0, den = 0, amax = 0, asym = 0;
  for (PetscInt j = 0; j < n; ++j) {
    const double xj = xs[j];
    xs[j] = xj + h;
    const std::vector<double> gp = gradient(energy.terms(), xs);
    const double sp = xs[j];
    xs[j] = xj - h;
    const std::vector<double> gm = gradient(energy.terms(), xs);
    const double sm = xs[j];
    xs[j] = xj;
    for (PetscInt i = 0; i < n; ++i) {
      const double hij = a[j * lda + i], fd = (gp[i] - gm[i]) / (sp - sm);
      num += (fd - hij) * (fd - hij);
      den += hij * hij;
      amax = std::max(amax, std::fabs(hij));
      asym = std::max(asym, std::fabs(hij - a[i * lda + j]));
    }
  }
  PetscCall(MatDenseRestoreArrayRead(D, &a));
  PetscCall(MatDestroy(&D));
  out->rel_fd = std::sqrt(num / den);
  out->asym = asym / amax;
  PetscFunctionReturn(0);
}

// Hessian checks at two configurations of one topology: the second assembly takes the
// in-place path, which also verifies that the blocks come in the same order.
PetscErrorCode run_hessian_checks(const VertexMesh &m, int which, const std::vector<double> &x1,
                                  const std::vector<double> &x2, HessianCheck out[2])
{
  const int n = m.num_vertices;
  Energy energy(kBox, vertex_terms(m, which), make_dof_layout(std::vector<std::uint8_t>(n, 0), std::vector<std::uint8_t>(n, 1)),
                x1);
  Mat H;
  PetscFunctionBeginUser;
  PetscCall(energy.create_hessian(&H));
  PetscCall(check_hessian(energy, H, x1, 1e-6, &out[0]));
  PetscCall(check_hessian(energy, H, x2, 1e-6, &out[1]));
  PetscCall(MatDestroy(&H));
  PetscFunctionReturn(0);
}

const char *kTermNames[4] = {"CellVolume", "CellArea", "BoundaryTension", "all three"};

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
    const double err = gradient_error(vertex_terms(t.mesh, which), t.x, 1e-6);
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
    ASSERT_EQ(run_hessian_checks(t1.mesh, which, t1.x, t2.x, c), 0);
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
  const std::vector<double> g = gradient(terms, whole.x), gw = gradient(terms, wrapped.x);
  double gmax = 0;
  for (double v : g) gmax = std::max(gmax, std::fabs(v));
  for (std::size_t i = 0; i < g.size(); ++i) EXPECT_NEAR(gw[i], g[i], 1e-11 * gmax) << "entry " << i;
  // Cell volumes measured directly agree too.
  const MeshPositions a{whole.mesh, kBox, whole.x.data()}, b{wrapped.mesh, kBox, wrapped.x.data()};
  for (int c = 0; c < whole.mesh.num_cells(); ++c) EXPECT_NEAR(cell_volume(b, c), cell_volume(a, c), 1e-12);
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
  const auto terms = vertex_terms(t.mesh, 3);
  EXPECT_NEAR(terms[0]->energy(kBox, t.x.data()), ev, 1e-12 * ev);
  EXPECT_NEAR(terms[1]->energy(kBox, t.x.data()), ea, 1e-12 * ea);
  EXPECT_NEAR(terms[2]->energy(kBox, t.x.data()), eg, 1e-12 * eg);
}

TEST(TissueTermsTiming, EnergyGradientOfAnR477Spheroid)
{
  const VoronoiTissue t = build_voronoi_tissue(kBox, {{{0, 0, 0}, 4.77}}, 1);
  const auto terms = vertex_terms(t.mesh, 3);
  std::vector<double> g(t.positions.size());
  const int reps = 200;
  double e = 0;
  const auto start = std::chrono::steady_clock::now();
  for (int r = 0; r < reps; ++r) {
    std::fill(g.begin(), g.end(), 0.0);
    for (const auto &term : terms) e += term->energy_gradient(kBox, t.positions.data(), g.data());
  }
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count() / reps;
  std::cout << "R = 4.77 spheroid (" << t.mesh.num_cells() << " cells, " << t.mesh.num_vertices
            << " vertices): energy + gradient of the three terms " << ms << " ms\n";
  EXPECT_GT(e, 0.0);
  // Target 0.5 ms on one core; the bound leaves room for a loaded test machine.
  EXPECT_LT(ms, 5.0);
}

} // namespace
