#pragma once
// Group sums of outward volume contributions (cell volumes). Energy and gradient visit each
// polygon once for its vertex mean c_p (relative to its first vertex) and vector area S_p, so
// that V_j = (1/3) sum_p s_p (c_p - r_j) . S_p with r_j the cell's reference vertex; the
// derivation is in docs/design/tissue.md.
#include "tissue/group_sum_term.hpp"

namespace sf {

class VolumeSumTerm : public GroupSumTerm {
public:
  double energy(const Box &box, const double *x) const override;
  double energy_gradient(const Box &box, const double *x, double *g) const override;

protected:
  VolumeSumTerm(std::string name, CellLoops loops, PolygonGroups polygons, GroupPenalty penalty);

private:
  // Fills mean_ and area_vector_, and unwrapped_ (every loop entry relative to its polygon's
  // first vertex) for the gradient.
  void polygon_moments(const Box &box, const double *x) const;
  // V_j from the polygon moments (after polygon_moments); keeps its offsets c_p - r_j in offsets_.
  double group_volume(const Box &box, const double *x, int j) const;
  // c_p - r for polygon p and a reference position r (minimum image).
  Vec3 offset(const Box &box, const double *x, Vec3 r, int p) const
  {
    return box.delta(r, load(x, polygons_.loop_nodes[polygons_.loop_offsets[p]])) + mean_[p];
  }

  PolygonGroups polygons_;
  std::vector<int> reference_; // per group: its reference node
  mutable std::vector<Vec3> mean_, area_vector_, weight_; // per polygon
  mutable std::vector<double> sigma_;                     // per polygon
  mutable std::vector<Vec3> unwrapped_;                   // per loop entry
  mutable std::vector<Vec3> offsets_;                     // per group entry: c_p - r_j
};

} // namespace sf
