#pragma once
// Fiber angular term (kb/2) [1 + cos(theta_ijk)]^2 over consecutive bonds of one fiber;
// theta = pi for a straight fiber, so the term is quartic, not harmonic, near straightness.
#include "energy/fiber_kernels.hpp"
#include "energy/term.hpp"

namespace sf {

class BendTerm final : public Term {
public:
  BendTerm(std::vector<std::array<int, 3>> triplets, double stiffness);
  std::string_view name() const override { return "FiberBend"; }
  TermGroup group() const override { return TermGroup::Fiber; }
  double energy(const Box &box, const double *x) const override;
  double energy_gradient(const Box &box, const double *x, double *g) const override;
  void coupled_nodes(std::vector<std::array<int, 2>> &pairs) const override;
  void add_hessian(const Box &box, const double *x, HessianSink &sink) const override;
  const std::vector<std::array<int, 3>> &triplets() const { return triplets_; }
  double stiffness() const { return k_; }

private:
  std::vector<std::array<int, 3>> triplets_;
  double k_;
  ElementTable<3> table_;             // roles in the order i, k, j (as the scalar loop added them)
  mutable ElementScratch<3> scratch_; // of energy_gradient
};

} // namespace sf
