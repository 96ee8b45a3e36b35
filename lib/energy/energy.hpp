#pragma once
// The composite energy: a sum of Terms over node-indexed positions, exposed to PETSc as
// objective, gradient and a preallocated sparse Hessian (block size 3) over the free DOFs.
#include <petscmat.h>
#include <petsctao.h>

#include <memory>
#include <string>
#include <vector>

#include "energy/dof_layout.hpp"
#include "energy/term.hpp"

namespace sf {

class Energy {
public:
  Energy(Box box, std::vector<std::unique_ptr<Term>> terms, DofLayout layout, std::vector<double> positions);

  const Box &box() const { return box_; }
  const DofLayout &layout() const { return layout_; }
  const std::vector<std::unique_ptr<Term>> &terms() const { return terms_; }
  // Hands the terms over (to build the Energy of a changed topology); this Energy is then
  // unusable. Positions go with std::move(positions()).
  std::vector<std::unique_ptr<Term>> release_terms() { return std::move(terms_); }
  // Node-indexed positions, fixed nodes included. Objective callbacks overwrite the free
  // entries with the iterate they are given: after a solve, scatter the solution.
  std::vector<double> &positions() { return x_; }
  const std::vector<double> &positions() const { return x_; }

  PetscErrorCode create_vector(Vec *X) const;
  PetscErrorCode scatter(Vec X);      // X -> free entries of positions()
  PetscErrorCode gather(Vec X) const; // positions() -> X

  // TAO callbacks. A non-finite energy or gradient is an error naming the term and the
  // context (stage, step) set by the protocol.
  PetscErrorCode objective(Vec X, PetscReal *f);
  PetscErrorCode objective_gradient(Vec X, PetscReal *f, Vec G);
  PetscErrorCode hessian(Vec X, Mat H);
  PetscErrorCode create_hessian(Mat *H) const; // exact preallocation, pattern built once

  // Energies at the current positions().
  double group_energy(TermGroup group) const { return group_energy(group, x_.data()); }
  // The same sum at other positions (node-indexed, as positions()).
  double group_energy(TermGroup group, const double *x) const;
  // The energy of the named term, or of the named part of a fused term (CellArea, say).
  double term_energy(std::string_view name) const;
  void set_context(std::string context) { context_ = std::move(context); }
  const std::string &context() const { return context_; }
  // Adds mu I to every assembled Hessian (regularises exact zero modes for factorisations).
  void set_hessian_shift(double mu) { hessian_shift_ = mu; }
  long evaluations() const { return evaluations_; }

private:
  PetscErrorCode check_finite(double total, const double *g);

  Box box_;
  std::vector<std::unique_ptr<Term>> terms_;
  DofLayout layout_;
  std::vector<double> x_, g_;
  mutable HessianSink sink_; // records the emission order of the last Hessian created
  double hessian_shift_ = 0;
  std::string context_ = "set-up";
  long evaluations_ = 0;
};

// Energy sum a solver minimises, as a TAO objective/gradient/Hessian context.
PetscErrorCode TaoEnergyObjective(Tao, Vec X, PetscReal *f, void *ctx);
PetscErrorCode TaoEnergyObjectiveGradient(Tao, Vec X, PetscReal *f, Vec G, void *ctx);
PetscErrorCode TaoEnergyHessian(Tao, Vec X, Mat H, Mat P, void *ctx);

} // namespace sf
