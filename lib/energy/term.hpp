#pragma once
// One additive contribution to the composite energy. Terms work on node-indexed, flat
// coordinate arrays (fixed nodes included); the assembler maps free nodes to DOFs.
#include <array>
#include <string_view>
#include <vector>

#include "core/box.hpp"
#include "energy/hessian_sink.hpp"

namespace sf {

// The model part a term belongs to: E_FB is the Fiber group's sum, the vertex-model energy the
// VertexModel group's; a reconnection rebuilds the VertexModel terms.
enum class TermGroup { Fiber, VertexModel, Linker, Inclusion };

// The energy of one named part of a term (a fused term sums several).
struct PartEnergy {
  std::string_view name;
  double energy;
};

class Term {
public:
  virtual ~Term() = default;
  virtual std::string_view name() const = 0;
  virtual TermGroup group() const = 0;
  virtual double energy(const Box &box, const double *x) const = 0;
  // Returns the energy and adds its gradient to g (node-indexed, same layout as x).
  virtual double energy_gradient(const Box &box, const double *x, double *g) const = 0;
  // Node pairs whose Hessian block can be non-zero (each unordered pair once, i != j).
  virtual void coupled_nodes(std::vector<std::array<int, 2>> &pairs) const = 0;
  // Emits the Hessian as 3x3 node blocks, in the same order on every call for one topology.
  virtual void add_hessian(const Box &box, const double *x, HessianSink &sink) const = 0;
  // Appends the energies of the parts this term sums; a term of one part is that part.
  virtual void part_energies(const Box &box, const double *x, std::vector<PartEnergy> &parts) const
  {
    parts.push_back({name(), energy(box, x)});
  }
};

} // namespace sf
