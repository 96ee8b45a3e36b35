// Fiber energy terms: finite-difference checks of the stretching and bending gradients and of
// the assembled Hessian (across the periodic boundary, with unwrapped positions), closed-form
// single-bond / single-triplet / straight-fiber energies, the unstrained lattice, the DOF
// layout and the non-finite energy diagnostics.
#include <gtest/gtest.h>
#include <petscmat.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "core/rng.hpp"
#include "energy/bend_term.hpp"
#include "energy/energy.hpp"
#include "energy/spring_term.hpp"
#include "network/fcc_builder.hpp"
#include "observe/fiber_observables.hpp"
#include "scene/fiber_scene.hpp"
#include "term_checks.hpp"

namespace {

using namespace sf;
using test::check_hessian;
using test::energy_gradient_error;
using test::HessianCheck;

const double kL0 = 2.0 * std::numbers::sqrt2; // fiber rest length 2 sqrt 2

// Every coordinate of every node (fixed ones included) displaced uniformly in [-amp, amp].
std::vector<double> perturbed_positions(const FiberNetwork &net, double amp, std::uint64_t seed)
{
  std::vector<double> x = net.flat_positions();
  Rng rng(seed, 77);
  for (double &v : x) v += rng.uniform(-amp, amp);
  return x;
}

// The small test network: L = 8 (4 sites per axis, coordinates -3, -1, 1, 3), fixed layers at
// z = +-3, bond retention 0.8.
FiberNetwork small_network() { return build_fcc_network({8.0, 0.8, 2}); }

std::unique_ptr<Energy> make_energy(const FiberNetwork &net, const std::vector<double> &x, double ks, double kb,
                                    bool with_stretch = true, bool with_bend = true)
{
  std::vector<std::unique_ptr<Term>> terms;
  if (with_stretch)
    terms.push_back(std::make_unique<SpringTerm>("FiberStretch", TermGroup::Fiber, net.bonds, ks,
                                                 std::vector<double>(net.bonds.size(), net.rest_length)));
  if (with_bend) terms.push_back(std::make_unique<BendTerm>(net.triplets, kb));
  std::vector<std::uint8_t> used(net.num_nodes(), 0);
  for (const auto &b : net.bonds) used[b[0]] = used[b[1]] = 1;
  return std::make_unique<Energy>(net.box, std::move(terms), make_dof_layout(net.fixed, used), x);
}

double vec_norm(const std::vector<double> &v)
{
  double s = 0;
  for (double a : v) s += a * a;
  return std::sqrt(s);
}

// Number of bonds whose raw (unwrapped) coordinate difference exceeds L/2 in x or in y.
int wrapping_bonds(const FiberNetwork &net, const std::vector<double> &x, int axis)
{
  int count = 0;
  for (const auto &b : net.bonds)
    if (std::fabs(x[3 * b[1] + axis] - x[3 * b[0] + axis]) > 0.5 * net.box.L) ++count;
  return count;
}

// ---------------------------------------------------------------------------------------------
// Gradients against central differences.

TEST(FiberTerms, GradientsMatchFiniteDifferencesAcrossPeriodicBoundary)
{
  const FiberNetwork net = small_network();
  ASSERT_GT(net.num_bonds(), 50);
  ASSERT_GT(net.triplets.size(), 20u);
  const std::vector<double> x = perturbed_positions(net, 0.3, 11);
  // The L = 8 lattice has sites at x, y = +-3 bonded through the boundary (raw difference 6 >
  // L/2 = 4); the perturbation of 0.3 keeps them wrapping.
  EXPECT_GT(wrapping_bonds(net, x, 0), 0);
  EXPECT_GT(wrapping_bonds(net, x, 1), 0);

  const double h = 1e-6;
  const SpringTerm stretch("FiberStretch", TermGroup::Fiber, net.bonds, 10.0,
                           std::vector<double>(net.bonds.size(), net.rest_length));
  const BendTerm bend(net.triplets, 1.0);
  EXPECT_LT(test::gradient_error(stretch, net.box, x, h), 1e-6);
  EXPECT_LT(test::gradient_error(bend, net.box, x, h), 1e-6);

  // Combined: ks and kb chosen so that both terms contribute gradients of the same order (with
  // the paper's kb/ks = 1e-4 the bending part would be invisible in the combined check).
  const double ks = 1.0, kb = 100.0;
  std::vector<double> gs(x.size(), 0.0), gb(x.size(), 0.0);
  const SpringTerm s1("FiberStretch", TermGroup::Fiber, net.bonds, ks, std::vector<double>(net.bonds.size(), kL0));
  const BendTerm b1(net.triplets, kb);
  s1.energy_gradient(net.box, x.data(), gs.data());
  b1.energy_gradient(net.box, x.data(), gb.data());
  const double ratio = vec_norm(gs) / vec_norm(gb);
  EXPECT_GT(ratio, 0.1);
  EXPECT_LT(ratio, 10.0);

  auto energy = make_energy(net, x, ks, kb);
  double rel = -1;
  ASSERT_EQ(energy_gradient_error(*energy, x, h, &rel), 0);
  EXPECT_LT(rel, 1e-6);
}

TEST(FiberTerms, UnwrappedPositionsGiveTheSameEnergy)
{
  const FiberNetwork net = small_network();
  const std::vector<double> x = perturbed_positions(net, 0.3, 12);
  const double L = net.box.L;
  // Shift some nodes by a whole period towards the other side of the box: in x, in y, and in
  // both at once. The shifted nodes form an independent set (no two share a bond or a triplet)
  // so that every raw separation stays within one wrap (< 1.5 L), the documented validity
  // range of Box::delta: a shifted node lies within L/2 + 0.3 .. L of the origin and its
  // unshifted partners within L/2 - 1 + 0.3, so raw differences stay below 1.5 L = 12.
  std::vector<std::uint8_t> blocked(net.num_nodes(), 0);
  std::vector<std::vector<int>> partners(net.num_nodes());
  for (const auto &b : net.bonds) {
    partners[b[0]].push_back(b[1]);
    partners[b[1]].push_back(b[0]);
  }
  for (const auto &t : net.triplets)
    for (int p : t)
      for (int q : t)
        if (p != q) partners[p].push_back(q);
  std::vector<double> xs = x;
  int shifted = 0;
  for (int i = 0; i < net.num_nodes(); i += 3) {
    if (blocked[i]) continue;
    blocked[i] = 1;
    for (int q : partners[i]) blocked[q] = 1;
    const int axis = shifted % 3 == 2 ? -1 : shifted % 3; // -1: both x and y
    for (int c = 0; c < 2; ++c)
      if (axis < 0 || axis == c) xs[3 * i + c] += xs[3 * i + c] > 0 ? -L : L;
    ++shifted;
  }
  ASSERT_GE(shifted, 6);
  for (int i = 0; i < net.num_nodes(); ++i)
    for (int q : partners[i])
      for (int c = 0; c < 2; ++c) ASSERT_LT(std::fabs(xs[3 * q + c] - xs[3 * i + c]), 1.5 * L);
  // And the shifts did produce raw differences beyond one half period that did not exist before.
  EXPECT_GT(wrapping_bonds(net, xs, 0) + wrapping_bonds(net, xs, 1), 0);

  const SpringTerm stretch("FiberStretch", TermGroup::Fiber, net.bonds, 10.0, std::vector<double>(net.bonds.size(), kL0));
  const BendTerm bend(net.triplets, 1.0);
  for (const Term *t : {static_cast<const Term *>(&stretch), static_cast<const Term *>(&bend)}) {
    const double e = t->energy(net.box, x.data()), es = t->energy(net.box, xs.data());
    ASSERT_GT(e, 0.0);
    // Only rounding differs: adding L to a coordinate of size ~3 loses ~2 bits.
    EXPECT_NEAR(es, e, 1e-12 * e) << t->name();
    std::vector<double> g(x.size(), 0.0), gsh(x.size(), 0.0);
    t->energy_gradient(net.box, x.data(), g.data());
    t->energy_gradient(net.box, xs.data(), gsh.data());
    const double gn = vec_norm(g);
    for (std::size_t i = 0; i < g.size(); ++i) EXPECT_NEAR(gsh[i], g[i], 1e-11 * gn) << t->name() << " entry " << i;
  }
}

// ---------------------------------------------------------------------------------------------
// Hessian against central differences of the gradient; preallocation and in-place re-assembly.

PetscErrorCode run_hessian_checks(Energy &energy, const std::vector<double> &x1, const std::vector<double> &x2,
                                  HessianCheck *c1, HessianCheck *c2)
{
  Mat H;
  PetscFunctionBeginUser;
  PetscCall(energy.create_hessian(&H));
  PetscCall(check_hessian(energy, H, x1, 1e-6, c1));
  if (!c1->hessian_rc) PetscCall(check_hessian(energy, H, x2, 1e-6, c2));
  PetscCall(MatDestroy(&H));
  PetscFunctionReturn(0);
}

void expect_good_hessian(const HessianCheck &c, const char *what, double expected_unneeded)
{
  EXPECT_EQ(c.hessian_rc, 0) << what << ": assembly failed (pattern not preallocated?)";
  EXPECT_GT(c.n, 0) << what;
  EXPECT_LT(c.rel_fd, 1e-6) << what;
  EXPECT_GE(c.rel_fd, 0.0) << what;
  // Each (i, j) and (j, i) entry receives the same products in the same order: exact symmetry
  // up to at most an ulp.
  EXPECT_LE(c.asym, 1e-15) << what;
  EXPECT_GE(c.asym, 0.0) << what;
  EXPECT_EQ(c.mallocs, 0.0) << what << ": assembly needed extra allocation";
  EXPECT_EQ(c.nz_unneeded, expected_unneeded) << what << ": preallocation is not exact";
}

TEST(FiberTerms, HessianMatchesFiniteDifferencesAndReassemblesInPlace)
{
  const FiberNetwork net = small_network();
  const std::vector<double> x1 = perturbed_positions(net, 0.3, 21);
  const std::vector<double> x2 = perturbed_positions(net, 0.3, 22);
  EXPECT_GT(wrapping_bonds(net, x1, 0) + wrapping_bonds(net, x1, 1), 0);
  EXPECT_GT(wrapping_bonds(net, x2, 0) + wrapping_bonds(net, x2, 1), 0);

  struct Case {
    const char *what;
    bool stretch, bend;
  } cases[] = {{"stretch only", true, false}, {"bend only", false, true}, {"stretch + bend", true, true}};
  for (const auto &cs : cases) {
    auto energy = make_energy(net, x1, 1.0, 100.0, cs.stretch, cs.bend);
    // The pattern is exact: every preallocated block receives values, except that the diagonal
    // block of every DOF is always preallocated, and in the bend-only energy the DOF nodes that
    // lie in no triplet (they have bonds, hence are DOFs) leave their 3 x 3 diagonal unset.
    std::vector<std::uint8_t> in_element(net.num_nodes(), 0);
    if (cs.stretch)
      for (const auto &b : net.bonds) in_element[b[0]] = in_element[b[1]] = 1;
    if (cs.bend)
      for (const auto &t : net.triplets) in_element[t[0]] = in_element[t[1]] = in_element[t[2]] = 1;
    double unneeded = 0;
    for (int node : energy->layout().node_of_dof) unneeded += in_element[node] ? 0 : 9;
    if (!cs.stretch) {
      EXPECT_GT(unneeded, 0.0) << "the bend-only case should exercise this";
    }
    HessianCheck c1, c2;
    ASSERT_EQ(run_hessian_checks(*energy, x1, x2, &c1, &c2), 0) << cs.what;
    expect_good_hessian(c1, cs.what, unneeded);
    expect_good_hessian(c2, cs.what, unneeded);
    // Re-assembly at the second configuration reuses the pattern.
    EXPECT_EQ(c2.nz_used, c1.nz_used) << cs.what;
  }
}

// ---------------------------------------------------------------------------------------------
// Closed-form physics.

TEST(FiberTerms, SingleBondStretch)
{
  // E = ks (l - l0)^2 / 2 with l = l0 + d; dE/dx_1 = ks d u (u: unit vector from node 0 to node
  // 1), so the force on node 1 is -ks d u: magnitude ks d, along the bond. Once inside the box
  // and once across the periodic boundary in x and y.
  const double ks = 10.0, d = 0.137;
  const Box box; // L = 32
  const Vec3 u = (1.0 / 3.0) * Vec3{1, 2, -2};
  for (const Vec3 x0 : {Vec3{1.5, -2.0, 0.5}, Vec3{15.5, 15.2, 0.5}}) {
    Vec3 x1 = x0 + (kL0 + d) * u;
    const bool wraps = x1.x > 0.5 * box.L || x1.y > 0.5 * box.L;
    if (x1.x > 0.5 * box.L) x1.x -= box.L;
    if (x1.y > 0.5 * box.L) x1.y -= box.L;
    const std::vector<double> x = {x0.x, x0.y, x0.z, x1.x, x1.y, x1.z};
    const SpringTerm spring("s", TermGroup::Fiber, {{0, 1}}, ks, {kL0});
    std::vector<double> g(6, 0.0);
    const double e = spring.energy_gradient(box, x.data(), g.data());
    EXPECT_NEAR(e, 0.5 * ks * d * d, 1e-13) << "wraps " << wraps;
    const Vec3 f1{-g[3], -g[4], -g[5]};
    EXPECT_NEAR(norm(f1), ks * d, 1e-12);
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(f1[c], -ks * d * u[c], 1e-12);
      EXPECT_NEAR(g[c] + g[3 + c], 0.0, 1e-14); // Newton's third law
    }
    double st, stl;
    spring.tension_sums(box, x.data(), &st, &stl);
    EXPECT_NEAR(st, ks * d, 1e-12);
    EXPECT_NEAR(stl, ks * d * (kL0 + d), 1e-12);
  }
}

TEST(FiberTerms, MinimumImageJustBeyondHalfABox)
{
  // L = 8: a raw separation of 4.5 (> L/2) is the image -3.5; -4.5 is +3.5; 3.9 stays. A
  // spring along x whose end node is unwrapped by +L (raw 4.5, true length 3.5) has energy
  // ks (3.5 - l0)^2 / 2 and pushes its end node towards -x (the spring is stretched and the
  // partner lies at -3.5).
  const Box box{8.0, 6.0};
  EXPECT_EQ(box.delta({0, 0, 0}, {4.5, -4.5, 4.5}).x, -3.5);
  EXPECT_EQ(box.delta({0, 0, 0}, {4.5, -4.5, 4.5}).y, 3.5);
  EXPECT_EQ(box.delta({0, 0, 0}, {4.5, -4.5, 4.5}).z, 4.5); // z is not periodic
  EXPECT_EQ(box.delta({0, 0, 0}, {3.9, -3.9, 0}).x, 3.9);
  EXPECT_EQ(box.delta({0, 0, 0}, {3.9, -3.9, 0}).y, -3.9);
  EXPECT_EQ(box.delta({1, 1, 0}, {12, -10, 0}).x, 3.0);  // raw 11 = 1.375 L: one wrap
  EXPECT_EQ(box.delta({1, 1, 0}, {12, -10, 0}).y, -3.0); // raw -11
  const double ks = 2.0;
  const SpringTerm spring("s", TermGroup::Fiber, {{0, 1}}, ks, {kL0});
  const std::vector<double> x = {0.25, 0.5, 0.0, 4.75, 0.5, 0.0};
  std::vector<double> g(6, 0.0);
  const double e = spring.energy_gradient(box, x.data(), g.data());
  EXPECT_NEAR(e, 0.5 * ks * (3.5 - kL0) * (3.5 - kL0), 1e-14);
  // dE/dx_1 = ks (l - l0) * (unit vector from 0 to 1) = ks (3.5 - l0) * (-1, 0, 0).
  EXPECT_NEAR(g[3], -ks * (3.5 - kL0), 1e-14);
  EXPECT_NEAR(g[0], ks * (3.5 - kL0), 1e-14);
}

// Three nodes i = j + a, j, k = j + b with angle theta between arms a and b of lengths la, lb,
// in a generic (non-axis-aligned) plane. Returns E and the node-indexed gradient.
struct Bent {
  double e;
  std::vector<double> g, x;
  Vec3 a, b;
};
Bent bent_triplet(double theta, double kb, double la, double lb)
{
  // Orthonormal pair (e1, e2) spanning a tilted plane.
  const Vec3 e1 = (1.0 / 3.0) * Vec3{2, 1, 2};
  const Vec3 e2 = (1.0 / std::sqrt(2.0)) * Vec3{1, 0, -1} ; // e1 . e2 = (2 - 2)/(3 sqrt 2) = 0
  const Vec3 xj{0.3, -1.1, 2.7};
  Bent r;
  r.a = la * e1;
  r.b = lb * (std::cos(theta) * e1 + std::sin(theta) * e2);
  const Vec3 xi = xj + r.a, xk = xj + r.b;
  r.x = {xi.x, xi.y, xi.z, xj.x, xj.y, xj.z, xk.x, xk.y, xk.z};
  r.g.assign(9, 0.0);
  const BendTerm bend({{0, 1, 2}}, kb);
  r.e = bend.energy_gradient(Box{}, r.x.data(), r.g.data());
  return r;
}

// Checks the gradient of E(theta) = (kb/2)(1 + cos theta)^2 geometrically: the angle does not
// depend on arm lengths, so dE/dx_i is perpendicular to a, lies in the plane, and has magnitude
// |dE/dtheta| / la with dE/dtheta = -kb (1 + cos theta) sin theta; likewise for node k. The
// total force and torque vanish (translation and rotation invariance).
void expect_bend_gradient(const Bent &r, double theta, double kb, double la, double lb, double tol)
{
  const double dedtheta = -kb * (1.0 + std::cos(theta)) * std::sin(theta);
  const Vec3 gi{r.g[0], r.g[1], r.g[2]}, gj{r.g[3], r.g[4], r.g[5]}, gk{r.g[6], r.g[7], r.g[8]};
  EXPECT_NEAR(norm(gi), std::fabs(dedtheta) / la, tol);
  EXPECT_NEAR(norm(gk), std::fabs(dedtheta) / lb, tol);
  EXPECT_NEAR(dot(gi, r.a), 0.0, tol);
  EXPECT_NEAR(dot(gk, r.b), 0.0, tol);
  const Vec3 nrm = cross(r.a, r.b);
  EXPECT_NEAR(dot(gi, nrm), 0.0, tol * norm(nrm));
  const Vec3 sum = gi + gj + gk;
  EXPECT_NEAR(norm(sum), 0.0, tol);
  const Vec3 xj{r.x[3], r.x[4], r.x[5]};
  const Vec3 torque = cross(load(r.x.data(), 0) - xj, gi) + cross(load(r.x.data(), 2) - xj, gk);
  EXPECT_NEAR(norm(torque), 0.0, tol * (la + lb));
}

TEST(FiberTerms, BentTripletEnergy)
{
  const double kb = 0.7, la = kL0, lb = 2.6;
  const double pi = std::numbers::pi;

  // theta = pi: straight, E = 0 and no force (1 + cos theta = O(eps) from rounding only).
  {
    const Bent r = bent_triplet(pi, kb, la, lb);
    EXPECT_LE(r.e, kb * 1e-30);
    for (double v : r.g) EXPECT_LE(std::fabs(v), 1e-15);
  }

  // theta = pi - phi, phi = 0.1. Exactly, 1 + cos theta = 1 - cos phi = 2 sin^2(phi/2), so
  //   E = (kb/2) (2 sin^2(phi/2))^2 = 2 kb sin^4(phi/2),
  // and the quartic law is E4 = kb phi^4 / 8 = 2 kb (phi/2)^4. Hence E / E4 = sinc^4(phi/2) with
  // sinc(s) = sin(s)/s = 1 - s^2/6 + s^4/120 - ..., i.e.
  //   E / E4 = 1 - (2/3) s^2 + (1/5) s^4 - ... = 1 - phi^2/6 + phi^4/80 - ...   (s = phi/2).
  // The series alternates with decreasing terms (sin^4 s = (3 - 4 cos 2s + cos 4s)/8 has
  // coefficients of sign (-1)^n for n >= 2), so the quartic law is accurate to a relative
  // phi^2/6 = 1.67e-3 and, after the first correction, 0 <= E/E4 - (1 - phi^2/6) <= phi^4/80.
  {
    const double phi = 0.1, theta = pi - phi;
    const Bent r = bent_triplet(theta, kb, la, lb);
    const double e4 = kb * std::pow(phi, 4) / 8.0;
    const double ratio = r.e / e4;
    EXPECT_LT(std::fabs(ratio - 1.0), phi * phi / 6.0);
    EXPECT_GT(ratio - (1.0 - phi * phi / 6.0), 0.0);
    EXPECT_LT(ratio - (1.0 - phi * phi / 6.0), std::pow(phi, 4) / 80.0);
    // And the exact closed form, to rounding: 1 + cos theta ~ 5e-3 is formed by cancellation,
    // losing ~log2(200) bits, so the relative accuracy of E is ~1e-13.
    EXPECT_NEAR(r.e, 2.0 * kb * std::pow(std::sin(phi / 2), 4), 1e-12 * r.e);
    expect_bend_gradient(r, theta, kb, la, lb, 1e-14);
  }

  // theta = pi/2: cos theta = 0, E = kb/2.
  {
    const Bent r = bent_triplet(pi / 2, kb, la, lb);
    EXPECT_NEAR(r.e, 0.5 * kb, 1e-15);
    expect_bend_gradient(r, pi / 2, kb, la, lb, 1e-14);
  }
}


TEST(FiberTerms, AffineShearOfStraightFiber)
{
  // A straight fiber along (0, 1, 1) from the lower fixed layer (z = -15) to the upper one
  // (z = +15) in the default box (L = 32, H = 30): n = 15 bonds of vector (0, 2, 2), i.e. of
  // rest length 2 sqrt 2. The affine shear y -> y + gamma z maps each bond vector (0, 2, 2) to
  // (0, 2 + 2 gamma, 2), so every bond has length
  //   l(gamma) = sqrt((2 + 2 gamma)^2 + 2^2) = 2 sqrt((1 + gamma)^2 + 1),
  // the stretch energy is n ks (l(gamma) - l0)^2 / 2, and all bonds stay parallel: bend energy 0.
  const int n = 15;
  const double ks = 10.0, kb = 1.0;
  FiberNetwork net;
  for (int m = 0; m <= n; ++m) {
    net.position.push_back({0.5, -15.0 + 2 * m, -15.0 + 2 * m});
    net.fixed.push_back(m == 0 || m == n);
    net.cavity_boundary.push_back(0);
    if (m > 0) net.bonds.push_back({m - 1, m});
    if (m > 0 && m < n) net.triplets.push_back({m - 1, m, m + 1});
  }
  const FiberScene scene = make_fiber_scene(net, ks, kb);
  const std::vector<double> ref = scene.reference_positions();
  EXPECT_EQ(scene.energy->layout().num_blocks(), n - 1);
  for (double gamma : {0.0, 0.05, 0.3, 0.5, -0.2}) {
    std::vector<double> x = ref;
    apply_boundary_shear(scene.network, gamma, x);                   // fixed layers
    for (int m = 1; m < n; ++m) x[3 * m + 1] = ref[3 * m + 1] + gamma * ref[3 * m + 2]; // free nodes
    const double l = 2.0 * std::sqrt((1 + gamma) * (1 + gamma) + 1.0);
    const double expected = n * ks * (l - kL0) * (l - kL0) / 2.0;
    const double es = scene.stretch->energy(scene.network.box, x.data());
    EXPECT_NEAR(es, expected, 1e-12 * std::max(expected, 1.0)) << "gamma " << gamma;
    // Parallel bonds: 1 + cos theta is rounding only, E_b ~ kb eps^2 per triplet.
    EXPECT_LE(scene.bend->energy(scene.network.box, x.data()), n * kb * 1e-28) << "gamma " << gamma;
    const FiberObservables o = measure_fiber(scene, x, ref, gamma);
    EXPECT_NEAR(o.e_fb, expected, 1e-12 * std::max(expected, 1.0));
    EXPECT_NEAR(o.nonaffinity, 0.0, 1e-13); // exactly affine
  }
}

// ---------------------------------------------------------------------------------------------
// The unstrained lattice and the DOF layout.

PetscErrorCode gradient_at_positions(Energy &energy, double *f, std::vector<double> *g)
{
  Vec X, G;
  PetscFunctionBeginUser;
  PetscCall(energy.create_vector(&X));
  PetscCall(VecDuplicate(X, &G));
  PetscCall(energy.gather(X));
  PetscCall(energy.objective_gradient(X, f, G));
  PetscInt n;
  PetscCall(VecGetSize(G, &n));
  const PetscScalar *a;
  PetscCall(VecGetArrayRead(G, &a));
  g->assign(a, a + n);
  PetscCall(VecRestoreArrayRead(G, &a));
  PetscCall(VecDestroy(&X));
  PetscCall(VecDestroy(&G));
  PetscFunctionReturn(0);
}

TEST(FiberTerms, UnstrainedLatticeHasNoEnergyStressOrForce)
{
  const SceneSpec spec; // L = 32, p = 0.91, ks = 10, kb = 0.001, no cavities
  ASSERT_EQ(spec.cavities.count, 0);
  FiberScene scene = build_fiber_scene(spec, 3);
  ASSERT_EQ(scene.network.box.L, 32.0);
  ASSERT_GT(scene.network.num_bonds(), 10000);
  const std::vector<double> ref = scene.reference_positions();
  // Every bond has length exactly 2 sqrt 2 = rest length (sqrt(8) is 2 sqrt(2) correctly
  // rounded), every triplet is straight: E_stretch is exactly 0, E_bend only rounding
  // (1 + cos theta ~ eps).
  const FiberObservables o = measure_fiber(scene, ref, ref, 0.0);
  EXPECT_EQ(o.e_stretch, 0.0);
  EXPECT_LT(o.e_bend, 1e-20);
  EXPECT_LT(o.e_fb, 1e-20);
  EXPECT_EQ(o.sigma, 0.0);
  EXPECT_EQ(o.tension, 0.0);
  EXPECT_EQ(o.nonaffinity, 0.0);

  double f = -1;
  std::vector<double> g;
  ASSERT_EQ(gradient_at_positions(*scene.energy, &f, &g), 0);
  EXPECT_LT(f, 1e-20);
  EXPECT_EQ(g.size(), static_cast<std::size_t>(scene.energy->layout().num_dofs()));
  double gmax = 0;
  for (double v : g) gmax = std::max(gmax, std::fabs(v));
  // Per triplet |dE/dx| <= kb (1 + cos theta) * 2/l ~ 1e-3 * 4.4e-16 * 0.7; a node has a few.
  EXPECT_LT(gmax, 1e-16);
}

void expect_layout_excludes_fixed_and_isolated(const FiberScene &scene, bool expect_isolated)
{
  const FiberNetwork &net = scene.network;
  const DofLayout &layout = scene.energy->layout();
  const std::vector<int> deg = net.degrees();
  int eligible = 0, isolated_free = 0;
  for (int i = 0; i < net.num_nodes(); ++i) {
    const bool is_dof = !net.fixed[i] && deg[i] > 0;
    eligible += is_dof;
    isolated_free += !net.fixed[i] && deg[i] == 0;
    if (is_dof) {
      ASSERT_GE(layout.dof_of_node[i], 0) << "node " << i;
      EXPECT_EQ(layout.node_of_dof[layout.dof_of_node[i]], i);
    } else {
      EXPECT_EQ(layout.dof_of_node[i], -1) << "node " << i << (net.fixed[i] ? " (fixed)" : " (isolated)");
    }
  }
  for (int node : layout.node_of_dof) {
    EXPECT_FALSE(net.fixed[node]) << "fixed node " << node << " is a DOF";
    EXPECT_GT(deg[node], 0) << "isolated node " << node << " is a DOF";
  }
  EXPECT_EQ(layout.num_blocks(), eligible);
  EXPECT_EQ(layout.num_dofs(), 3 * eligible);
  // node_of_dof is increasing (blocks in node order) and without repeats.
  EXPECT_TRUE(std::is_sorted(layout.node_of_dof.begin(), layout.node_of_dof.end()));
  EXPECT_EQ(std::adjacent_find(layout.node_of_dof.begin(), layout.node_of_dof.end()), layout.node_of_dof.end());
  // The runs (what scatter and gather copy) are node_of_dof in maximal pieces.
  std::vector<int> from_runs;
  for (const DofRun &r : layout.runs) {
    EXPECT_EQ(r.first_block, static_cast<int>(from_runs.size()));
    EXPECT_GT(r.count, 0);
    if (!from_runs.empty()) EXPECT_GT(r.first_node, from_runs.back() + 1) << "two runs that are one";
    for (int k = 0; k < r.count; ++k) from_runs.push_back(r.first_node + k);
  }
  EXPECT_EQ(from_runs, layout.node_of_dof);
  EXPECT_GT(layout.runs.size(), 1u) << "the fixed nodes split the blocks";
  if (expect_isolated) {
    EXPECT_GT(isolated_free, 0) << "no isolated free node: the exclusion is not exercised";
  }
  Vec X;
  ASSERT_EQ(scene.energy->create_vector(&X), 0);
  PetscInt n;
  PetscCallVoid(VecGetSize(X, &n));
  EXPECT_EQ(n, 3 * eligible);
  PetscCallVoid(VecDestroy(&X));
}

TEST(FiberTerms, DofLayoutHasNoFixedOrIsolatedNodes)
{
  const SceneSpec spec;
  const FiberScene scene = build_fiber_scene(spec, 3);
  int fixed = 0;
  for (auto f : scene.network.fixed) fixed += f;
  EXPECT_EQ(fixed, 768); // 2 layers x 128 sites x 3 phantom nodes
  expect_layout_excludes_fixed_and_isolated(scene, false);

  // At p = 0.3 a free node loses all four bonds with probability 0.7^4 = 0.24: many isolated.
  SceneSpec sparse;
  sparse.network.L = 16;
  sparse.network.p = 0.3;
  expect_layout_excludes_fixed_and_isolated(build_fiber_scene(sparse, 3), true);
}

// ---------------------------------------------------------------------------------------------
// Non-finite energies are errors that name the term and the context.

struct CapturedError {
  std::string message; // message of the initial error
  int calls = 0;
};

PetscErrorCode capture_error(MPI_Comm, int, const char *, const char *, PetscErrorCode n, PetscErrorType p,
                             const char *mess, void *ctx)
{
  auto *c = static_cast<CapturedError *>(ctx);
  if (p == PETSC_ERROR_INITIAL && mess && c->message.empty()) c->message = mess;
  ++c->calls;
  return n;
}

struct NanOutcome {
  PetscErrorCode rc_return = 0, rc_objective = 0, rc_captured = 0, rc_hessian = 0;
  CapturedError captured, captured_hessian;
};

PetscErrorCode evaluate_with_nan(Energy &energy, int nan_dof, NanOutcome *out)
{
  Vec X, G;
  PetscReal f;
  PetscFunctionBeginUser;
  PetscCall(energy.create_vector(&X));
  PetscCall(VecDuplicate(X, &G));
  PetscCall(energy.gather(X));
  PetscCall(VecSetValue(X, nan_dof, std::numeric_limits<double>::quiet_NaN(), INSERT_VALUES));
  PetscCall(VecAssemblyBegin(X));
  PetscCall(VecAssemblyEnd(X));

  PetscCall(PetscPushErrorHandler(PetscReturnErrorHandler, nullptr));
  out->rc_return = energy.objective_gradient(X, &f, G);
  out->rc_objective = energy.objective(X, &f);
  PetscCall(PetscPopErrorHandler());

  energy.set_context("unit test step 7");
  PetscCall(PetscPushErrorHandler(capture_error, &out->captured));
  out->rc_captured = energy.objective_gradient(X, &f, G);
  PetscCall(PetscPopErrorHandler());

  PetscCall(VecDestroy(&X));
  PetscCall(VecDestroy(&G));
  PetscFunctionReturn(0);
}

TEST(FiberTerms, NonFiniteEnergyNamesTermAndContext)
{
  const FiberNetwork net = small_network();
  const std::vector<double> x = perturbed_positions(net, 0.3, 31);
  auto energy = make_energy(net, x, 10.0, 0.001);
  const DofLayout &layout = energy->layout();
  ASSERT_GT(layout.num_blocks(), 0);
  // A free node with at least one bond (every DOF node has one), its y coordinate.
  const int block = layout.num_blocks() / 2;
  NanOutcome out;
  ASSERT_EQ(evaluate_with_nan(*energy, 3 * block + 1, &out), 0);
  EXPECT_NE(out.rc_return, 0);
  EXPECT_NE(out.rc_objective, 0);
  EXPECT_NE(out.rc_captured, 0);
  EXPECT_GT(out.captured.calls, 0);
  const std::string &m = out.captured.message;
  EXPECT_TRUE(m.find("FiberStretch") != std::string::npos || m.find("FiberBend") != std::string::npos) << m;
  // The stretching term comes first and the node has a bond: it is the one named.
  EXPECT_NE(m.find("FiberStretch"), std::string::npos) << m;
  EXPECT_NE(m.find("unit test step 7"), std::string::npos) << m;
}

PetscErrorCode evaluate_coincident_bond(NanOutcome *out)
{
  // Two free nodes of one spring at the same point: l = 0, the energy ks l0^2 / 2 is finite but
  // the gradient ks (l - l0) d / l is 0/0: the gradient path of the check must catch it.
  FiberNetwork net;
  net.position = {{0.5, 0.5, 0.0}, {0.5, 0.5, 0.0}};
  net.fixed = {0, 0};
  net.cavity_boundary = {0, 0};
  net.bonds = {{0, 1}};
  auto energy = make_energy(net, net.flat_positions(), 10.0, 0.001);
  Vec X, G;
  PetscReal f;
  PetscFunctionBeginUser;
  PetscCall(energy->create_vector(&X));
  PetscCall(VecDuplicate(X, &G));
  PetscCall(energy->gather(X));
  energy->set_context("coincident nodes");
  PetscCall(PetscPushErrorHandler(capture_error, &out->captured));
  out->rc_captured = energy->objective_gradient(X, &f, G);
  PetscCall(PetscPopErrorHandler());
  // The objective alone is finite and must succeed.
  out->rc_objective = energy->objective(X, &f);
  // The Hessian of a zero-length bond is 0/0 too: the assembly names the term.
  Mat H;
  PetscCall(energy->create_hessian(&H));
  PetscCall(PetscPushErrorHandler(capture_error, &out->captured_hessian));
  out->rc_hessian = energy->hessian(X, H);
  PetscCall(PetscPopErrorHandler());
  PetscCall(MatDestroy(&H));
  PetscCall(VecDestroy(&X));
  PetscCall(VecDestroy(&G));
  PetscFunctionReturn(0);
}

TEST(FiberTerms, NonFiniteGradientOrHessianWithFiniteEnergyIsAnError)
{
  NanOutcome out;
  ASSERT_EQ(evaluate_coincident_bond(&out), 0);
  EXPECT_NE(out.rc_captured, 0);
  EXPECT_EQ(out.rc_objective, 0);
  const std::string &m = out.captured.message;
  EXPECT_NE(m.find("gradient"), std::string::npos) << m;
  EXPECT_NE(m.find("FiberStretch"), std::string::npos) << m;
  EXPECT_NE(m.find("coincident nodes"), std::string::npos) << m;
  EXPECT_NE(out.rc_hessian, 0);
  const std::string &h = out.captured_hessian.message;
  EXPECT_NE(h.find("non-finite Hessian in term FiberStretch"), std::string::npos) << h;
  EXPECT_NE(h.find("coincident nodes"), std::string::npos) << h;
}

} // namespace
