#pragma once
// Central finite-difference checks of Terms: the gradient against energy differences and the
// assembled Hessian against gradient differences (shared by the term tests).
#include <petscmat.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "energy/energy.hpp"

namespace sf::test {

// Gradient of a sum of terms (node-indexed).
inline std::vector<double> gradient(const Box &box, const std::vector<std::unique_ptr<Term>> &terms, const std::vector<double> &x)
{
  std::vector<double> g(x.size(), 0.0);
  for (const auto &t : terms) t->energy_gradient(box, x.data(), g.data());
  return g;
}

// ||g_fd - g|| / ||g|| by central differences of the energy over every coordinate.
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
  return std::sqrt(num / den);
}

struct HessianCheck {
  double rel_fd = -1; // ||H - H_fd||_F / ||H||_F
  double asym = -1;   // max |H_ij - H_ji| / max |H_ij|
  double mallocs = -1;
};

// Assembles the Hessian of `energy` (every node a DOF, in node order) at x into H and compares
// each column with central differences of the analytic gradient.
inline PetscErrorCode check_hessian(Energy &energy, Mat H, const std::vector<double> &x, double h, HessianCheck *out)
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
    const std::vector<double> gp = gradient(energy.box(), energy.terms(), xs);
    const double sp = xs[j];
    xs[j] = xj - h;
    const std::vector<double> gm = gradient(energy.box(), energy.terms(), xs);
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

} // namespace sf::test
