// What adding a term takes (docs/design/energy.md, "Adding a term"), shown with a toy term that
// the code does not have: a harmonic tether E = (k/2) sum_i |x_i - a_i|^2 pulling nodes to fixed
// anchors. Its own code (the class below), its test (finite differences through
// tests/term_checks.hpp and a value derived by hand), and its one registration line (here the
// push into the Energy's term list; in a scene, the same line in make_fiber_scene or
// append_vertex_model_terms) are all it needs: the Energy, the solvers and the relaxer take it
// as they take every term.
#include <gtest/gtest.h>
#include <petscmat.h>

#include <memory>
#include <vector>

#include "energy/energy.hpp"
#include "energy/spring_term.hpp"
#include "solve/relaxer.hpp"
#include "term_checks.hpp"

namespace {

using namespace sf;

class HarmonicTether final : public Term {
public:
  HarmonicTether(std::vector<int> nodes, std::vector<Vec3> anchors, double k) : nodes_(std::move(nodes)), anchors_(std::move(anchors)), k_(k) {}
  std::string_view name() const override { return "Tether"; }
  TermGroup group() const override { return TermGroup::Inclusion; }
  double energy(const Box &, const double *x) const override
  {
    double e = 0;
    for (std::size_t i = 0; i < nodes_.size(); ++i) {
      const Vec3 d = load(x, nodes_[i]) - anchors_[i];
      e += dot(d, d);
    }
    return 0.5 * k_ * e;
  }
  double energy_gradient(const Box &box, const double *x, double *g) const override
  {
    for (std::size_t i = 0; i < nodes_.size(); ++i) add_to(g, nodes_[i], k_ * (load(x, nodes_[i]) - anchors_[i]));
    return energy(box, x);
  }
  void coupled_nodes(std::vector<std::array<int, 2>> &) const override {} // one node per element: diagonal blocks only
  void add_hessian(const Box &, const double *, HessianSink &sink) const override
  {
    const double block[9] = {k_, 0, 0, 0, k_, 0, 0, 0, k_};
    for (int node : nodes_) sink.add(node, node, block);
  }

private:
  std::vector<int> nodes_;
  std::vector<Vec3> anchors_;
  double k_;
};

// Node 0 fixed at the origin, node 1 free; a spring (K_S, l0) between them and a tether (k_t)
// pulling node 1 to (d, 0, 0).
std::unique_ptr<Energy> spring_and_tether(double ks, double l0, double kt, double d, std::vector<double> x)
{
  std::vector<std::unique_ptr<Term>> terms;
  terms.push_back(std::make_unique<SpringTerm>("FiberStretch", TermGroup::Fiber, std::vector<std::array<int, 2>>{{0, 1}}, ks,
                                               std::vector<double>{l0}));
  terms.push_back(std::make_unique<HarmonicTether>(std::vector<int>{1}, std::vector<Vec3>{{d, 0, 0}}, kt)); // the registration line
  return std::make_unique<Energy>(Box{}, std::move(terms), make_dof_layout({1, 0}, {1, 1}), std::move(x));
}

TEST(AddedTerm, GradientAndHessianMatchFiniteDifferences)
{
  const std::vector<double> x = {0, 0, 0, 1.3, 0.4, -0.2};
  const HarmonicTether tether({1}, {{2.0, 0.1, 0.0}}, 3.0);
  EXPECT_LT(test::gradient_error(tether, Box{}, x, 1e-6), 1e-8);
  std::unique_ptr<Energy> energy = spring_and_tether(10.0, 1.0, 3.0, 2.0, x);
  Mat H;
  ASSERT_EQ(energy->create_hessian(&H), 0);
  test::HessianCheck check;
  ASSERT_EQ(test::check_hessian(*energy, H, x, 1e-6, &check), 0);
  EXPECT_LT(check.rel_fd, 1e-6);
  EXPECT_EQ(check.mallocs, 0);
  MatDestroy(&H);
}

// The minimum by hand: along x, K_S (x - l0) + k_t (x - d) = 0, so x = (K_S l0 + k_t d) / (K_S + k_t)
// = (10 + 6) / 13 for K_S = 10, l0 = 1, k_t = 3, d = 2; y = z = 0.
TEST(AddedTerm, RelaxesToTheMinimumDerivedByHand)
{
  std::unique_ptr<Energy> energy = spring_and_tether(10.0, 1.0, 3.0, 2.0, {0, 0, 0, 1.5, 0.3, -0.2});
  RelaxSpec spec;
  spec.criterion = Criterion::Gradient;
  ASSERT_EQ(PetscOptionsInsertString(nullptr, "-tao_type fire -tao_gatol 1e-12 -tao_grtol 0"), 0);
  Relaxer relaxer(*energy, spec);
  ASSERT_EQ(relaxer.setup(), 0);
  RelaxStats stats;
  ASSERT_EQ(relaxer.relax(&stats), 0);
  ASSERT_EQ(PetscOptionsClear(nullptr), 0);
  EXPECT_TRUE(stats.converged());
  const std::vector<double> &x = energy->positions();
  EXPECT_NEAR(x[3], 16.0 / 13.0, 1e-10);
  EXPECT_NEAR(x[4], 0.0, 1e-10);
  EXPECT_NEAR(x[5], 0.0, 1e-10);
  EXPECT_NEAR(energy->group_energy(TermGroup::Inclusion), 0.5 * 3.0 * (2.0 - 16.0 / 13.0) * (2.0 - 16.0 / 13.0), 1e-12);
}

} // namespace
