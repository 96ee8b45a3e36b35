// Fixed-topology spring-network control: the inclusion's realised connectivity, matched
// floppy/rigid scenes, permanent linkers through a sheared run, the active contraction rule,
// and the force-based stopping rule.
#include <gtest/gtest.h>
#include <petsctao.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

#include "core/rng.hpp"
#include "interface/active_contraction.hpp"
#include "observe/h5.hpp"
#include "observe/run_file.hpp"
#include "protocol/shear_run.hpp"
#include "scene/fiber_scene.hpp"
#include "solve/relaxer.hpp"

namespace {

using namespace sf;

const double kBond = 2.0 * std::sqrt(2.0);

SceneSpec toy_spec(const char *type, double L, double radius, int linkers)
{
  SceneSpec spec;
  spec.network.L = L;
  spec.cavities.count = 1;
  spec.cavities.radius = radius;
  spec.inclusion.type = type;
  spec.linkers.count = linkers;
  return spec;
}

// FCC sites of the L = 32 lattice (odd coordinates, (x+15)/2 + (y+15)/2 + (z+15)/2 even)
// within distance 6 of the origin, by shells of d^2 = x^2 + y^2 + z^2 (all odd, so d^2 is
// 3 mod 8): 3 -> 4 sites, 11 -> 12, 19 -> 12, 27 -> 4 + 12, 35 -> 24; half of each
// shell's sign combinations have the right parity. Total 68.
std::vector<Vec3> radius6_sites()
{
  std::vector<Vec3> sites;
  for (int x = -5; x <= 5; x += 2)
    for (int y = -5; y <= 5; y += 2)
      for (int z = -5; z <= 5; z += 2)
        if (((x + 15) / 2 + (y + 15) / 2 + (z + 15) / 2) % 2 == 0 && x * x + y * y + z * z < 36)
          sites.push_back({double(x), double(y), double(z)});
  return sites;
}

int nearest_neighbour_pairs(const std::vector<Vec3> &sites)
{
  int n = 0;
  for (std::size_t i = 0; i < sites.size(); ++i)
    for (std::size_t j = i + 1; j < sites.size(); ++j) n += std::fabs(norm(sites[i] - sites[j]) - kBond) < 1e-9;
  return n;
}

TEST(ToyControl, RigidInclusionKeepsEveryNearestNeighbourBond)
{
  const std::vector<Vec3> expected = radius6_sites();
  ASSERT_EQ(expected.size(), 68u);
  const int expected_bonds = nearest_neighbour_pairs(expected);
  FiberScene scene = build_fiber_scene(toy_spec("rigid", 32, 6, 80), 3);
  const SpringInclusion &inc = scene.inclusion;
  ASSERT_EQ(inc.num_nodes(), 68);
  for (const Vec3 &s : expected) {
    bool found = false;
    for (const Vec3 &r : inc.sites) found = found || norm(r - s) < 1e-12;
    EXPECT_TRUE(found) << "site " << s.x << " " << s.y << " " << s.z;
  }
  EXPECT_EQ(static_cast<int>(inc.bonds.size()), expected_bonds);
  EXPECT_EQ(expected_bonds, 282); // z_I = 2 * 282 / 68 = 8.29, the paper's "z ~ 8"
  EXPECT_NEAR(inc.coordination(), 2.0 * 282 / 68, 1e-12);
}

TEST(ToyControl, FloppyInclusionHasExactlyZFour)
{
  FiberScene floppy = build_fiber_scene(toy_spec("floppy", 32, 6, 80), 3);
  FiberScene rigid = build_fiber_scene(toy_spec("rigid", 32, 6, 80), 3);
  const SpringInclusion &inc = floppy.inclusion;
  EXPECT_EQ(inc.bonds.size(), 136u); // N_b = z N_n / 2 = 4 * 68 / 2
  EXPECT_DOUBLE_EQ(inc.coordination(), 4.0);
  std::vector<int> degree(inc.num_nodes(), 0);
  for (const auto &b : inc.bonds) ++degree[b[0]], ++degree[b[1]];
  for (int d : degree) EXPECT_GE(d, 3);
  const std::set<std::array<int, 2>> all(rigid.inclusion.bonds.begin(), rigid.inclusion.bonds.end());
  for (const auto &b : inc.bonds) EXPECT_TRUE(all.count(b)) << "a floppy bond that is not a lattice bond";
}

TEST(ToyControl, FloppyAndRigidShareNetworkSitesAndLinkers)
{
  FiberScene floppy = build_fiber_scene(toy_spec("floppy", 32, 6, 80), 5);
  FiberScene rigid = build_fiber_scene(toy_spec("rigid", 32, 6, 80), 5);
  EXPECT_EQ(floppy.network.bonds, rigid.network.bonds);
  ASSERT_EQ(floppy.inclusion.num_nodes(), rigid.inclusion.num_nodes());
  for (int i = 0; i < floppy.inclusion.num_nodes(); ++i)
    EXPECT_EQ(norm(floppy.inclusion.sites[i] - rigid.inclusion.sites[i]), 0.0);
  EXPECT_EQ(floppy.linkers->pairs(), rigid.linkers->pairs());
  EXPECT_EQ(floppy.energy->positions(), rigid.energy->positions());
}

TEST(ToyControl, LinkersReplaceCutBondsAndStartForceFree)
{
  FiberScene scene = build_fiber_scene(toy_spec("rigid", 32, 6, 80), 7);
  ASSERT_NE(scene.linkers, nullptr);
  ASSERT_EQ(scene.linkers->size(), 80u);
  std::set<int> fiber_nodes;
  const std::vector<double> &x = scene.energy->positions();
  for (const auto &p : scene.linkers->pairs()) {
    EXPECT_LT(p[0], scene.first_inclusion_node());
    EXPECT_GE(p[1], scene.first_inclusion_node());
    EXPECT_TRUE(scene.network.cavity_boundary[p[0]]);
    fiber_nodes.insert(p[0]);
    EXPECT_NEAR(norm(load(x.data(), p[1]) - load(x.data(), p[0])), kBond, 1e-12) << "a linker spans one cut bond";
  }
  EXPECT_EQ(fiber_nodes.size(), 80u) << "at most one linker per fiber node";
  for (double r : scene.linkers->rest_lengths()) EXPECT_NEAR(r, kBond, 1e-12);
  EXPECT_EQ(scene.linkers->energy(scene.network.box, x.data()), 0.0);
  EXPECT_EQ(scene.inclusion_springs->energy(scene.network.box, x.data()), 0.0);
}

TEST(ToyControl, IntactAndVoidedScenesBuildNoAttachments)
{
  SceneSpec spec;
  spec.network.L = 12;
  FiberScene intact = build_fiber_scene(spec, 1);
  EXPECT_EQ(intact.inclusion.num_nodes(), 0);
  EXPECT_EQ(intact.linkers, nullptr);
  EXPECT_EQ(intact.inclusion_springs, nullptr);
  EXPECT_EQ(intact.energy->terms().size(), 1u) << "the fiber term only";
}

// Linkers given as arrays: fixed current lengths, rest lengths the contraction writes.
class ArrayRestLengths final : public RestLengths {
public:
  ArrayRestLengths(const double *lengths, double *rest, std::size_t n) : lengths_(lengths), rest_(rest), n_(n) {}
  std::size_t count() const override { return n_; }
  double length(const Box &, const double *, std::size_t i) const override { return lengths_[i]; }
  double rest_length(std::size_t i) const override { return rest_[i]; }
  void set_rest_length(std::size_t i, double rest) override { rest_[i] = rest; }

private:
  const double *lengths_;
  double *rest_;
  std::size_t n_;
};

TEST(ToyControl, ContractionRuleFollowsTheGeometricUpdate)
{
  ContractionRule rule{0.2, 0.5, 0.01, 0.2};
  double lengths[3] = {1.0, 1.5, 0.2};
  double rest[3] = {1.0, 1.0, 0.205};
  ArrayRestLengths linkers(lengths, rest, 3);
  EXPECT_EQ(contract(rule, Box{}, nullptr, linkers), 1u);
  EXPECT_DOUBLE_EQ(rest[0], 0.2 + 0.5 * 0.8); // l_aim + q (l0 - l_aim)
  EXPECT_DOUBLE_EQ(rest[1], 1.0);             // |l - l0| = 0.5 > 0.2: paused, not removed
  EXPECT_DOUBLE_EQ(rest[2], 0.205);           // within the stopping tolerance of l_aim
  EXPECT_FALSE(contraction_finished(rule, linkers));
  double done[2] = {0.2, 0.209};
  EXPECT_TRUE(contraction_finished(rule, ArrayRestLengths(lengths, done, 2)));
}

// Repeated updates follow l0(m) = l_aim + q^m (l0(0) - l_aim), m counting the unpaused updates,
// until l0 <= l_aim + 1e-3: from l0(0) = 1.1 with q = 0.97 that is m = ceil(ln(0.9 / 1e-3) /
// ln(1 / 0.97)) = ceil(223.3) = 224. The second linker is held stretched by 0.3 > 0.2 for its
// first 40 updates, so it pauses and then follows the same law 40 updates late.
TEST(ToyControl, ContractionRuleMatchesTheClosedFormAndPauses)
{
  const ContractionRule rule{0.2, 0.97, 1e-3, 0.2};
  const double start = 1.1;
  const auto closed_form = [&](int m) { return rule.aim + std::pow(rule.q, std::min(m, 224)) * (start - rule.aim); };
  double rest[2] = {start, start};
  for (int update = 1; update <= 400; ++update) {
    const bool held = update <= 40;
    const double lengths[2] = {rest[0] - 0.1, held ? rest[1] + 0.3 : rest[1] + 0.15};
    ArrayRestLengths linkers(lengths, rest, 2);
    EXPECT_EQ(contract(rule, Box{}, nullptr, linkers), (update <= 224 ? 1u : 0u) + (!held && update <= 264 ? 1u : 0u));
    EXPECT_NEAR(rest[0], closed_form(update), 1e-14) << "update " << update;
    EXPECT_NEAR(rest[1], closed_form(held ? 0 : update - 40), 1e-14) << "update " << update;
    EXPECT_EQ(contraction_finished(rule, linkers), update >= 264) << "update " << update;
  }
}

PetscErrorCode relax_with(Energy &energy, const RelaxSpec &spec, const char *options, Relaxer::IterationHook hook,
                          RelaxStats *stats)
{
  PetscFunctionBeginUser;
  PetscCall(PetscOptionsClear(nullptr));
  PetscCall(PetscOptionsInsertString(nullptr, options));
  {
    Relaxer relaxer(energy, spec);
    PetscCall(relaxer.setup());
    relaxer.set_iteration_hook(std::move(hook));
    PetscCall(relaxer.relax(stats));
  }
  PetscCall(PetscOptionsClear(nullptr));
  PetscFunctionReturn(0);
}

// Two free nodes on a line of springs between fixed ends, displaced from equilibrium.
std::unique_ptr<Energy> spring_chain()
{
  std::vector<std::unique_ptr<Term>> terms;
  terms.push_back(std::make_unique<SpringTerm>("Chain", TermGroup::Fiber, std::vector<std::array<int, 2>>{{0, 1}, {1, 2}, {2, 3}},
                                               1.0, std::vector<double>{1.0, 1.0, 1.0}));
  const std::vector<std::uint8_t> fixed{1, 0, 0, 1}, used{1, 1, 1, 1};
  return std::make_unique<Energy>(Box{}, std::move(terms), make_dof_layout(fixed, used),
                                  std::vector<double>{0, 0, 0, 1.3, 0.2, 0, 1.8, -0.1, 0.1, 3, 0, 0});
}

TEST(ToyControl, ForceCriterionStopsAtTheFirstIterationAllowed)
{
  RelaxSpec spec;
  spec.criterion = Criterion::Force;
  spec.force_sq_atol = 1e-10;
  RelaxStats quick;
  auto chain = spring_chain();
  ASSERT_EQ(relax_with(*chain, spec, "-tao_type fire", nullptr, &quick), 0);
  EXPECT_EQ(quick.reason, TAO_CONVERGED_USER);
  EXPECT_LT(quick.gnorm * quick.gnorm, 1e-10);
  ASSERT_LT(quick.iterations, 1000) << "the chain relaxes in far fewer than 1000 iterations";

  // The same chain with the toy rule "more than 1000 iterations": it must run on to 1001
  // exactly, although the force tolerance has held since `quick.iterations`.
  spec.min_iterations = 1001;
  RelaxStats held;
  chain = spring_chain();
  ASSERT_EQ(relax_with(*chain, spec, "-tao_type fire", nullptr, &held), 0);
  EXPECT_EQ(held.reason, TAO_CONVERGED_USER);
  EXPECT_EQ(held.iterations, 1001);
  EXPECT_LT(held.gnorm * held.gnorm, 1e-10);
}

// Shortens the rest lengths of the chain's first `n` springs by `rule` at every call.
Relaxer::IterationHook chain_contraction(Energy &chain, const ContractionRule &rule, std::size_t n, int *calls)
{
  auto *springs = const_cast<SpringTerm *>(static_cast<const SpringTerm *>(chain.terms()[0].get()));
  return [&chain, springs, rule, n, calls](PetscInt, Relaxer::HookOutcome *out) -> PetscErrorCode {
    ++*calls;
    SpringRestLengths linkers(*springs, n);
    out->changed = contract(rule, chain.box(), chain.positions().data(), linkers) > 0;
    out->done = contraction_finished(rule, linkers);
    return 0;
  };
}

TEST(ToyControl, NoStopWhileRestLengthsShorten)
{
  RelaxSpec spec;
  spec.criterion = Criterion::Force;
  spec.force_sq_atol = 1e-10;
  auto chain = spring_chain();
  int calls = 0;
  auto hook = chain_contraction(*chain, {0.5, 0.99, 1e-3, 10.0}, 3, &calls);
  RelaxStats stats;
  ASSERT_EQ(relax_with(*chain, spec, "-tao_type fire", hook, &stats), 0);
  EXPECT_EQ(stats.reason, TAO_CONVERGED_USER);
  // 0.5 + 0.99^n (1 - 0.5) <= 0.5 + 1e-3 needs n = ceil(ln(500) / ln(1/0.99)) = 619 updates.
  EXPECT_EQ(stats.hook_changes, 619);
  EXPECT_GT(stats.iterations, 619);
  EXPECT_EQ(calls, 619) << "a finished hook is not called again";
  for (double r : static_cast<const SpringTerm *>(chain->terms()[0].get())->rest_lengths()) EXPECT_LE(r, 0.5 + 1e-3);
  // Equilibrium of the shortened chain: the free nodes at thirds of the fixed span.
  EXPECT_NEAR(chain->positions()[3], 1.0, 1e-5);
  EXPECT_NEAR(chain->positions()[6], 2.0, 1e-5);
}

TEST(ToyControl, ForceFreeStartStillRunsTheHook)
{
  RelaxSpec spec;
  spec.criterion = Criterion::Force;
  auto chain = spring_chain();
  chain->positions() = {0, 0, 0, 1, 0, 0, 2, 0, 0, 3, 0, 0}; // every spring at rest: F = 0
  int calls = 0;
  auto hook = chain_contraction(*chain, {0.5, 0.9, 1e-3, 10.0}, 1, &calls); // first spring only
  RelaxStats stats;
  ASSERT_EQ(relax_with(*chain, spec, "-tao_type fire", hook, &stats), 0);
  EXPECT_EQ(stats.reason, TAO_CONVERGED_USER);
  EXPECT_GT(stats.hook_changes, 0) << "a converged start must not end the solve before the hook has run";
  // Equal tensions with rest lengths (r, 1, 1) over a span of 3: l_1 - r = (3 - l_1)/2 - 1,
  // so l_1 = (2r + 1)/3 with r = 0.5 + 0.5 * 0.9^n after n updates. |F| < 1e-5 bounds the error.
  const double r = 0.5 + 0.5 * std::pow(0.9, stats.hook_changes);
  EXPECT_NEAR(chain->positions()[3], (2 * r + 1) / 3, 5e-5);
}

TEST(ToyControl, LinkersStayPermanentThroughShear)
{
  SceneSpec spec = toy_spec("floppy", 20, 4.5, 12);
  spec.linkers.active = true;
  spec.linkers.contraction = {0.2, 0.99, 0.01, 0.2};
  spec.shear.gamma_max = 0.01;
  spec.relax.criterion = Criterion::Force;
  spec.relax.force_sq_atol = 1e-8;
  spec.relax.min_iterations = 1001;
  spec.progress = false;
  spec.output = (std::filesystem::temp_directory_path() / "spherofiber-toy-permanent.h5").string();
  std::filesystem::remove(spec.output);
  RealizationOutcome outcome;
  ASSERT_EQ(run_shear_realization(spec, 0, nullptr, &outcome), 0);

  const FiberScene initial = build_fiber_scene(spec, realisation_seed(spec.seed, 0));
  const RunRecord run = read_run_file(spec.output);
  ASSERT_EQ(run.steps.size(), 3u);
  EXPECT_GT(run.steps[0].contraction_updates, 0);
  EXPECT_LT(run.steps[0].attached.linker_rest_mean, kBond - 0.5) << "active linkers shortened at gamma = 0";
  for (std::size_t k = 1; k < run.steps.size(); ++k) {
    EXPECT_EQ(run.steps[k].contraction_updates, 0);
    EXPECT_EQ(run.steps[k].attached.linker_rest_mean, run.steps[0].attached.linker_rest_mean);
    EXPECT_GT(run.steps[k].reason, 0);
  }
  h5::File f = h5::File::open_read(spec.output);
  const std::vector<std::int64_t> pairs = f.read_ints("/linkers/pairs");
  ASSERT_EQ(pairs.size(), 2 * initial.linkers->size());
  for (std::size_t i = 0; i < initial.linkers->size(); ++i) {
    EXPECT_EQ(pairs[2 * i], initial.linkers->pairs()[i][0]);
    EXPECT_EQ(pairs[2 * i + 1], initial.linkers->pairs()[i][1]);
  }
  EXPECT_EQ(f.read_attribute_double("/inclusion", "z_I"), 4.0);
  std::filesystem::remove(spec.output);
}

} // namespace
