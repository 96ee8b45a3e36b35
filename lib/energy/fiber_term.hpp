#pragma once
// The fiber network's energy, stretching (FiberStretch) and bending (FiberBend), as one term:
// the gradient comes from the fused pass (energy/fiber_pass.hpp), which computes each bond once
// for both parts; energies, the Hessian and the observables' sums are the two parts' own.
#include "energy/bend_term.hpp"
#include "energy/fiber_pass.hpp"
#include "energy/spring_term.hpp"

namespace sf {

class FiberTerm final : public Term {
public:
  // Bonds of rest length `rest` and stiffness ks; triplets (i, j, k) over bonds i-j and j-k.
  FiberTerm(std::vector<std::array<int, 2>> bonds, std::vector<std::array<int, 3>> triplets, double ks, double rest, double kb);
  std::string_view name() const override { return "Fiber"; }
  TermGroup group() const override { return TermGroup::Fiber; }
  double energy(const Box &box, const double *x) const override { return stretch_.energy(box, x) + bend_.energy(box, x); }
  double energy_gradient(const Box &box, const double *x, double *g) const override;
  void coupled_nodes(std::vector<std::array<int, 2>> &pairs) const override;
  void add_hessian(const Box &box, const double *x, HessianSink &sink) const override;
  void part_energies(const Box &box, const double *x, std::vector<PartEnergy> &parts) const override;

  const SpringTerm &stretch() const { return stretch_; }
  const BendTerm &bend() const { return bend_; }

private:
  SpringTerm stretch_;
  BendTerm bend_;
  FiberTopology topology_;
  mutable FiberScratch scratch_; // of energy_gradient
  double rest_;
};

} // namespace sf
