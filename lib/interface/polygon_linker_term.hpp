#pragma once
// Spheroid-matrix linkers (paper, Eq. linker_energy): (K_LS/2) (l - l0)^2 between a fiber node
// and the centroid (vertex mean) of an exterior polygon; the centroid's force is shared equally
// by the polygon's vertices, so the gradient is exact. The linker set changes with renewal:
// add/remove between solves (a new linker is force free) and rebuild the Hessian pattern.
#include <cstdint>
#include <string>

#include "energy/term.hpp"
#include "interface/active_contraction.hpp"

namespace sf {

struct PolygonLinker {
  int fiber_node = -1;
  int polygon = -1;          // mesh polygon index at the current topology
  std::vector<int> vertices; // scene nodes of the polygon's vertices, in loop order
  double rest_length = 0;
  std::int64_t polygon_id = -1; // VertexMesh::polygon_ids entry: survives index renaming
};

class PolygonLinkerTerm final : public Term, public RestLengths {
public:
  explicit PolygonLinkerTerm(double stiffness);
  std::string_view name() const override { return "Linker"; }
  TermGroup group() const override { return TermGroup::Linker; }
  double energy(const Box &box, const double *x) const override;
  double energy_gradient(const Box &box, const double *x, double *g) const override;
  void coupled_nodes(std::vector<std::array<int, 2>> &pairs) const override;
  void add_hessian(const Box &box, const double *x, HessianSink &sink) const override;

  // Adds a force-free linker (rest length = current length) and returns its index.
  int add(const Box &box, const double *x, int fiber_node, int polygon, std::vector<int> vertices);
  void remove(int index); // the last linker takes its place
  std::vector<PolygonLinker> &linkers() { return linkers_; }
  const std::vector<PolygonLinker> &linkers() const { return linkers_; }
  double length(const Box &box, const double *x, int index) const;
  double stiffness() const { return k_; }

  // The rest lengths as the contraction sees them.
  std::size_t count() const override { return linkers_.size(); }
  double length(const Box &box, const double *x, std::size_t i) const override { return length(box, x, static_cast<int>(i)); }
  double rest_length(std::size_t i) const override { return linkers_[i].rest_length; }
  void set_rest_length(std::size_t i, double rest) override { linkers_[i].rest_length = rest; }

private:
  // Fiber node -> centroid vector (minimum image), centroid unwrapped next to vertex 0.
  Vec3 separation(const Box &box, const double *x, const PolygonLinker &l) const;
  std::vector<PolygonLinker> linkers_;
  double k_;
};

} // namespace sf
