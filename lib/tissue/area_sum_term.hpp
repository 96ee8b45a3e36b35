#pragma once
// Group sums of polygon areas (cell areas, or single exterior polygons). Energy and gradient
// visit each polygon once: its area and area gradient (all polygons at once, FanAreaBatch) are
// summed into the groups it belongs to, then scattered with the summed coefficients f'(A_j).
#include "tissue/fan_area_batch.hpp"
#include "tissue/group_sum_term.hpp"

namespace sf {

class AreaSumTerm : public GroupSumTerm {
public:
  double energy(const Box &box, const double *x) const override;
  double energy_gradient(const Box &box, const double *x, double *g) const override;

protected:
  AreaSumTerm(std::string name, CellLoops loops, PolygonGroups polygons, GroupPenalty penalty);

private:
  // Sum of f over the groups, given every polygon's area.
  double group_energy(const double *area, double *sigma) const;

  PolygonGroups polygons_;
  FanAreaBatch batch_;
  mutable std::vector<double> area_, sigma_; // per polygon: area, summed f'(A_j)
  mutable std::vector<Vec3> grad_;           // per loop entry: d area / d vertex
};

} // namespace sf
