#include "energy/fiber_term.hpp"

namespace sf {

FiberTerm::FiberTerm(std::vector<std::array<int, 2>> bonds, std::vector<std::array<int, 3>> triplets, double ks, double rest, double kb)
  : stretch_("FiberStretch", TermGroup::Fiber, bonds, ks, std::vector<double>(bonds.size(), rest)), bend_(triplets, kb),
    topology_(bonds, triplets), scratch_(topology_), rest_(rest)
{
}

double FiberTerm::energy_gradient(const Box &box, const double *x, double *g) const
{
  const FiberSums sums = fiber_pass(box, x, topology_, rest_, stretch_.stiffness(), bend_.stiffness(), scratch_, g);
  return 0.5 * stretch_.stiffness() * sums.stretch + 0.5 * bend_.stiffness() * sums.bend;
}

void FiberTerm::coupled_nodes(std::vector<std::array<int, 2>> &pairs) const
{
  stretch_.coupled_nodes(pairs);
  bend_.coupled_nodes(pairs);
}

// The parts in the order they were separate terms (the Hessian emission order is unchanged).
void FiberTerm::add_hessian(const Box &box, const double *x, HessianSink &sink) const
{
  stretch_.add_hessian(box, x, sink);
  bend_.add_hessian(box, x, sink);
}

void FiberTerm::part_energies(const Box &box, const double *x, std::vector<PartEnergy> &parts) const
{
  stretch_.part_energies(box, x, parts);
  bend_.part_energies(box, x, parts);
}

} // namespace sf
