#pragma once
// The one finite-difference harness of the term tests. Gradients against central differences of
// the energy, per term (node-indexed: also that energy_gradient accumulates into g and returns
// energy()) and through Energy (over the DOFs); the assembled Hessian against central
// differences of the gradient, column by column (symmetry, mallocs and unneeded nonzeros of the
// preallocation recorded) or along a random direction for systems too large to densify. A zero
// gradient or Hessian makes a check vacuous, so it fails.
#include <gtest/gtest.h>
#include <petscmat.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "core/rng.hpp"
#include "energy/energy.hpp"

namespace sf::test {

// Entries of a sequential Vec.
inline PetscErrorCode copy_out(Vec v, std::vector<double> &out)
{
  const PetscScalar *a;
  PetscInt n;
  PetscFunctionBeginUser;
  PetscCall(VecGetSize(v, &n));
  PetscCall(VecGetArrayRead(v, &a));
  out.assign(a, a + n);
  PetscCall(VecRestoreArrayRead(v, &a));
  PetscFunctionReturn(0);
}

// Sets one entry of X (a finite-difference displacement).
inline PetscErrorCode set_entry(Vec X, PetscInt i, double value)
{
  PetscFunctionBeginUser;
  PetscCall(VecSetValue(X, i, value, INSERT_VALUES));
  PetscCall(VecAssemblyBegin(X));
  PetscCall(VecAssemblyEnd(X));
  PetscFunctionReturn(0);
}

// Central-difference gradient of a Term over every node coordinate (fixed nodes included),
// returned as ||g_fd - g|| / ||g||. Also checks that energy_gradient adds to g (pre-filled
// with ones) and returns the same energy as energy().
inline double gradient_error(const Term &t, const Box &box, std::vector<double> x, double h)
{
  const std::size_t n = x.size();
  std::vector<double> g(n, 1.0);
  const double e = t.energy_gradient(box, x.data(), g.data());
  EXPECT_NEAR(e, t.energy(box, x.data()), 1e-14 * std::fabs(e)) << t.name();
  for (double &v : g) v -= 1.0; // energy_gradient accumulates into g
  double num = 0, den = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double xi = x[i];
    x[i] = xi + h;
    const double ep = t.energy(box, x.data());
    const double step_p = x[i];
    x[i] = xi - h;
    const double em = t.energy(box, x.data());
    const double step_m = x[i];
    x[i] = xi;
    const double fd = (ep - em) / (step_p - step_m);
    num += (fd - g[i]) * (fd - g[i]);
    den += g[i] * g[i];
  }
  EXPECT_GT(den, 0.0) << t.name() << ": zero gradient makes the check vacuous";
  return std::sqrt(num / den);
}

// Gradient of a sum of terms (node-indexed).
inline std::vector<double> gradient(const Box &box, const std::vector<std::unique_ptr<Term>> &terms, const std::vector<double> &x)
{
  std::vector<double> g(x.size(), 0.0);
  for (const auto &t : terms) t->energy_gradient(box, x.data(), g.data());
  return g;
}

// The same check for a sum of terms (their gradients accumulated, their energies added).
inline double gradient_error(const Box &box, const std::vector<std::unique_ptr<Term>> &terms, std::vector<double> x, double h)
{
  const std::vector<double> g = gradient(box, terms, x);
  auto energy = [&] {
    double e = 0;
    for (const auto &t : terms) e += t->energy(box, x.data());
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
  EXPECT_GT(den, 0.0) << "zero gradient makes the check vacuous";
  return std::sqrt(num / den);
}

// Central-difference check of Energy::objective_gradient over the free DOFs at node-indexed
// positions x: *rel = ||g_fd - g|| / ||g||.
inline PetscErrorCode energy_gradient_error(Energy &energy, const std::vector<double> &x, double h, double *rel)
{
  Vec X, G;
  PetscReal f, fp, fm;
  PetscFunctionBeginUser;
  energy.positions() = x;
  PetscCall(energy.create_vector(&X));
  PetscCall(VecDuplicate(X, &G));
  PetscCall(energy.gather(X));
  PetscCall(energy.objective_gradient(X, &f, G));
  PetscInt n;
  PetscCall(VecGetSize(X, &n));
  std::vector<double> g, x0;
  PetscCall(copy_out(G, g));
  PetscCall(copy_out(X, x0));
  double num = 0, den = 0;
  for (PetscInt i = 0; i < n; ++i) {
    const double xp = x0[i] + h, xm = x0[i] - h;
    PetscCall(set_entry(X, i, xp));
    PetscCall(energy.objective(X, &fp));
    PetscCall(set_entry(X, i, xm));
    PetscCall(energy.objective(X, &fm));
    PetscCall(set_entry(X, i, x0[i]));
    const double fd = (fp - fm) / (xp - xm);
    num += (fd - g[i]) * (fd - g[i]);
    den += g[i] * g[i];
  }
  PetscCheck(den > 0, PETSC_COMM_SELF, PETSC_ERR_PLIB, "zero gradient: the check would be vacuous");
  *rel = std::sqrt(num / den);
  PetscCall(energy.scatter(X));
  PetscCall(VecDestroy(&X));
  PetscCall(VecDestroy(&G));
  PetscFunctionReturn(0);
}

struct HessianCheck {
  PetscErrorCode hessian_rc = 0; // return code of Energy::hessian (assembly)
  double rel_fd = -1;            // ||H - H_fd||_F / ||H||_F
  double asym = -1;              // max |H_ij - H_ji| / max |H_ij|
  double mallocs = -1, nz_unneeded = -1, nz_used = -1;
  PetscInt n = 0;
};

// Assembles the Hessian into H at node-indexed positions x and compares every column with
// central differences of the analytic gradient.
inline PetscErrorCode check_hessian(Energy &energy, Mat H, const std::vector<double> &x, double h, HessianCheck *out)
{
  Vec X, Gp, Gm;
  PetscReal f;
  PetscFunctionBeginUser;
  energy.positions() = x;
  PetscCall(energy.create_vector(&X));
  PetscCall(VecDuplicate(X, &Gp));
  PetscCall(VecDuplicate(X, &Gm));
  PetscCall(energy.gather(X));
  // Assembly errors (a block outside the preallocated pattern) are reported, not raised.
  PetscCall(PetscPushErrorHandler(PetscReturnErrorHandler, nullptr));
  out->hessian_rc = energy.hessian(X, H);
  PetscCall(PetscPopErrorHandler());
  if (out->hessian_rc) PetscFunctionReturn(0);

  MatInfo info;
  PetscCall(MatGetInfo(H, MAT_LOCAL, &info));
  out->mallocs = info.mallocs;
  out->nz_unneeded = info.nz_unneeded;
  out->nz_used = info.nz_used;

  Mat D;
  PetscCall(MatConvert(H, MATSEQDENSE, MAT_INITIAL_MATRIX, &D));
  PetscInt n, lda;
  PetscCall(MatGetSize(D, &n, nullptr));
  PetscCall(MatDenseGetLDA(D, &lda));
  out->n = n;
  std::vector<double> dense(n * n); // row-major
  {
    const PetscScalar *a;
    PetscCall(MatDenseGetArrayRead(D, &a));
    for (PetscInt j = 0; j < n; ++j)
      for (PetscInt i = 0; i < n; ++i) dense[i * n + j] = a[j * lda + i];
    PetscCall(MatDenseRestoreArrayRead(D, &a));
  }
  PetscCall(MatDestroy(&D));

  double amax = 0, asym = 0;
  for (PetscInt i = 0; i < n; ++i)
    for (PetscInt j = 0; j < n; ++j) {
      amax = std::max(amax, std::fabs(dense[i * n + j]));
      asym = std::max(asym, std::fabs(dense[i * n + j] - dense[j * n + i]));
    }
  EXPECT_GT(amax, 0.0) << "zero Hessian makes the check vacuous";
  out->asym = asym / amax;

  std::vector<double> x0;
  PetscCall(copy_out(X, x0));
  double num = 0, den = 0;
  for (PetscInt j = 0; j < n; ++j) {
    const double xp = x0[j] + h, xm = x0[j] - h;
    PetscCall(set_entry(X, j, xp));
    PetscCall(energy.objective_gradient(X, &f, Gp));
    PetscCall(set_entry(X, j, xm));
    PetscCall(energy.objective_gradient(X, &f, Gm));
    PetscCall(set_entry(X, j, x0[j]));
    const PetscScalar *gp, *gm;
    PetscCall(VecGetArrayRead(Gp, &gp));
    PetscCall(VecGetArrayRead(Gm, &gm));
    for (PetscInt i = 0; i < n; ++i) {
      const double fd = (gp[i] - gm[i]) / (xp - xm);
      const double hij = dense[i * n + j];
      num += (fd - hij) * (fd - hij);
      den += hij * hij;
    }
    PetscCall(VecRestoreArrayRead(Gp, &gp));
    PetscCall(VecRestoreArrayRead(Gm, &gm));
  }
  out->rel_fd = std::sqrt(num / den);
  PetscCall(energy.scatter(X));
  PetscCall(VecDestroy(&X));
  PetscCall(VecDestroy(&Gp));
  PetscCall(VecDestroy(&Gm));
  PetscFunctionReturn(0);
}

// ||H v - (g(x + h v) - g(x - h v)) / 2h|| / ||H v|| for a random direction v over the DOFs, at
// the energy's current positions.
inline PetscErrorCode directional_hessian_error(Energy &energy, Mat H, double h, double *error)
{
  Vec x, v, xp, gp, gm, hv;
  PetscReal f;
  PetscFunctionBeginUser;
  PetscCall(energy.create_vector(&x));
  for (Vec *w : {&v, &xp, &gp, &gm, &hv}) PetscCall(VecDuplicate(x, w));
  PetscCall(energy.gather(x));
  PetscInt n;
  PetscScalar *a;
  PetscCall(VecGetLocalSize(v, &n));
  PetscCall(VecGetArray(v, &a));
  Rng rng(11, 2);
  for (PetscInt i = 0; i < n; ++i) a[i] = rng.uniform(-1, 1);
  PetscCall(VecRestoreArray(v, &a));
  PetscCall(energy.hessian(x, H));
  PetscCall(MatMult(H, v, hv));
  PetscCall(VecWAXPY(xp, h, v, x));
  PetscCall(energy.objective_gradient(xp, &f, gp));
  PetscCall(VecWAXPY(xp, -h, v, x));
  PetscCall(energy.objective_gradient(xp, &f, gm));
  PetscCall(VecAXPY(gp, -1.0, gm));
  PetscCall(VecScale(gp, 0.5 / h));
  PetscReal norm_hv, norm_diff;
  PetscCall(VecNorm(hv, NORM_2, &norm_hv));
  PetscCheck(norm_hv > 0, PETSC_COMM_SELF, PETSC_ERR_PLIB, "H v = 0: the check would be vacuous");
  PetscCall(VecAXPY(gp, -1.0, hv));
  PetscCall(VecNorm(gp, NORM_2, &norm_diff));
  *error = norm_diff / norm_hv;
  PetscCall(energy.scatter(x));
  for (Vec *w : {&x, &v, &xp, &gp, &gm, &hv}) PetscCall(VecDestroy(w));
  PetscFunctionReturn(0);
}

} // namespace sf::test
