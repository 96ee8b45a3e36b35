// Every kind of energy term through the same checks (tests/term_checks.hpp): the gradient against
// central differences of the energy (and energy_gradient accumulating and returning energy()),
// the assembled Hessian against central differences of the gradient (symmetric, no mallocs
// beyond its preallocation), and translation invariance (a uniform shift of every node leaves
// the energy unchanged and the forces sum to zero). Each term sits in a perturbed configuration
// that crosses the periodic boundary, so minimum images are exercised too. A new kind of term
// adds its case to kCases.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/rng.hpp"
#include "energy/fiber_term.hpp"
#include "interface/polygon_linker_term.hpp"
#include "network/fcc_builder.hpp"
#include "term_checks.hpp"
#include "tissue/mesh_geometry.hpp"
#include "tissue/vertex_terms.hpp"
#include "tissue/voronoi_tissue.hpp"

namespace {

using namespace sf;

const Box kBox; // L = 32, fixed layers at z = +-15

struct Configuration {
  Box box;
  std::unique_ptr<Term> term;
  std::vector<double> x; // node-indexed positions
};

void perturb(std::vector<double> &x, double amplitude, std::uint64_t seed)
{
  Rng rng(seed, 41);
  for (double &v : x) v += rng.uniform(-amplitude, amplitude);
}

// The L = 8 network (sites at -3 ... 3: its x and y bonds wrap around the periodic box).
enum class FiberPart { Stretch, Bend, Fused };
Configuration fiber_case(FiberPart part)
{
  const FiberNetwork net = build_fcc_network({8.0, 0.8, 2});
  Configuration c;
  c.box = net.box;
  c.x = net.flat_positions();
  perturb(c.x, 0.2, 5);
  if (part == FiberPart::Bend) c.term = std::make_unique<BendTerm>(net.triplets, 0.3);
  if (part == FiberPart::Stretch) c.term = std::make_unique<SpringTerm>("FiberStretch", TermGroup::Fiber, net.bonds, 10.0, std::vector<double>(net.bonds.size(), net.rest_length));
  if (part == FiberPart::Fused) c.term = std::make_unique<FiberTerm>(net.bonds, net.triplets, 10.0, net.rest_length, 0.3);
  return c;
}

// An R = 2 Voronoi spheroid centred on the periodic boundary x = 16, vertices perturbed.
struct Spheroid {
  VertexMesh mesh;
  std::vector<double> x;
};
Spheroid spheroid()
{
  VoronoiTissue t = build_voronoi_tissue(kBox, {{{16, 0, 0}, 2.0}}, 8);
  Spheroid s{std::move(t.mesh), std::move(t.positions)};
  perturb(s.x, 0.03, 3);
  return s;
}

Configuration vertex_case(int which)
{
  Spheroid s = spheroid();
  const CellMechanics m{10.0, 1.0, 5.4, 1.0, 1.0};
  Configuration c;
  c.box = kBox;
  if (which == 0) c.term = std::make_unique<CellVolumeTerm>(s.mesh, 0, m.k_v, m.v0);
  if (which == 1) c.term = std::make_unique<CellAreaTerm>(s.mesh, 0, m.k_a, m.s0, m.v0);
  if (which == 2) c.term = std::make_unique<BoundaryTensionTerm>(s.mesh, 0, m.gamma);
  c.x = std::move(s.x);
  return c;
}

// Linkers from fiber nodes near six exterior polygons to their centroids, stretched.
Configuration linker_case()
{
  Spheroid s = spheroid();
  auto term = std::make_unique<PolygonLinkerTerm>(1.0);
  const MeshPositions m{s.mesh, kBox, s.x.data(), 0};
  std::vector<int> chosen;
  for (int p = 0; p < s.mesh.num_polygons() && chosen.size() < 6; ++p)
    if (s.mesh.exterior[p]) chosen.push_back(p);
  for (int p : chosen) {
    const Vec3 node = polygon_centroid(m, p) + Vec3{0.6, -0.7, 0.8};
    s.x.insert(s.x.end(), {node.x, node.y, node.z});
  }
  for (std::size_t k = 0; k < chosen.size(); ++k) {
    const int p = chosen[k];
    std::vector<int> loop(s.mesh.polygon_loop(p), s.mesh.polygon_loop(p) + s.mesh.polygon_size(p));
    const int i = term->add(kBox, s.x.data(), s.mesh.num_vertices + static_cast<int>(k), p, loop);
    term->linkers()[i].rest_length *= 0.6;
  }
  return Configuration{kBox, std::move(term), std::move(s.x)};
}

struct TermCase {
  const char *name;
  std::function<Configuration()> make;
};
const TermCase kCases[] = {
  {"FiberStretch", [] { return fiber_case(FiberPart::Stretch); }}, {"FiberBend", [] { return fiber_case(FiberPart::Bend); }},
  {"Fiber", [] { return fiber_case(FiberPart::Fused); }},
  {"CellVolume", [] { return vertex_case(0); }},      {"CellArea", [] { return vertex_case(1); }},
  {"BoundaryTension", [] { return vertex_case(2); }}, {"PolygonLinker", [] { return linker_case(); }},
};

class EveryTerm : public ::testing::TestWithParam<TermCase> {};

TEST_P(EveryTerm, GradientMatchesFiniteDifferences)
{
  const Configuration c = GetParam().make();
  EXPECT_LT(test::gradient_error(*c.term, c.box, c.x, 1e-6), 1e-6);
}

TEST_P(EveryTerm, HessianMatchesFiniteDifferencesAndIsSymmetric)
{
  Configuration c = GetParam().make();
  const int n = static_cast<int>(c.x.size() / 3);
  std::vector<std::unique_ptr<Term>> terms;
  terms.push_back(std::move(c.term));
  Energy energy(c.box, std::move(terms), make_dof_layout(std::vector<std::uint8_t>(n, 0), std::vector<std::uint8_t>(n, 1)), c.x);
  Mat H;
  ASSERT_EQ(energy.create_hessian(&H), 0);
  test::HessianCheck check;
  ASSERT_EQ(test::check_hessian(energy, H, c.x, 1e-6, &check), 0);
  ASSERT_EQ(check.hessian_rc, 0) << "assembly outside the preallocated pattern";
  EXPECT_LT(check.rel_fd, 1e-5);
  EXPECT_LT(check.asym, 1e-12);
  EXPECT_EQ(check.mallocs, 0);
  MatDestroy(&H);
}

TEST_P(EveryTerm, TranslationLeavesTheEnergyAndZeroNetForce)
{
  const Configuration c = GetParam().make();
  std::vector<double> shifted = c.x;
  for (std::size_t i = 0; i < shifted.size(); ++i) shifted[i] += (i % 3 == 0 ? 0.37 : i % 3 == 1 ? -0.21 : 0.13);
  const double e = c.term->energy(c.box, c.x.data());
  EXPECT_NEAR(c.term->energy(c.box, shifted.data()), e, 1e-12 * std::fabs(e));
  std::vector<double> g(c.x.size(), 0.0);
  c.term->energy_gradient(c.box, c.x.data(), g.data());
  double net[3] = {0, 0, 0}, scale = 0;
  for (std::size_t i = 0; i < g.size(); ++i) {
    net[i % 3] += g[i];
    scale += std::fabs(g[i]);
  }
  ASSERT_GT(scale, 0.0) << "zero gradient makes the check vacuous";
  for (double f : net) EXPECT_LT(std::fabs(f), 1e-12 * scale);
}

INSTANTIATE_TEST_SUITE_P(Terms, EveryTerm, ::testing::ValuesIn(kCases),
                         [](const ::testing::TestParamInfo<TermCase> &info) { return std::string(info.param.name); });

} // namespace
