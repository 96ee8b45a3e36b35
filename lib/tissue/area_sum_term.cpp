#include "tissue/area_sum_term.hpp"

#include <algorithm>

#include "tissue/fan_kernels.hpp"

namespace sf {

AreaSumTerm::AreaSumTerm(std::string name, CellLoops loops, PolygonGroups polygons, GroupPenalty penalty)
  : GroupSumTerm(std::move(name), std::move(loops), FanQuantity::Area, penalty, polygons.max_face), polygons_(std::move(polygons)),
    batch_(polygons_.loop_offsets, polygons_.loop_nodes), area_(polygons_.num_polygons()),
    sigma_(polygons_.num_polygons()), grad_(polygons_.loop_nodes.size())
{
}

double AreaSumTerm::group_energy(const double *area, double *sigma) const
{
  const PolygonGroups &P = polygons_;
  const GroupPenalty &f = penalty();
  double e = 0;
  for (int j = 0; j < P.num_groups(); ++j) {
    double q = 0;
    for (int i = P.group_offsets[j]; i < P.group_offsets[j + 1]; ++i) q += area[P.faces[i]];
    e += f.value(q);
    if (!sigma) continue;
    const double d = f.first(q);
    for (int i = P.group_offsets[j]; i < P.group_offsets[j + 1]; ++i) sigma[P.faces[i]] += d;
  }
  return e;
}

double AreaSumTerm::energy(const Box &box, const double *x) const
{
  const PolygonGroups &P = polygons_;
  Vec3 u[kMaxPolygonVertices];
  for (int p = 0; p < P.num_polygons(); ++p) {
    const int n = P.loop_offsets[p + 1] - P.loop_offsets[p];
    unwrap_nodes(box, x, P.loop_nodes.data() + P.loop_offsets[p], n, u);
    area_[p] = fan_area(n, u);
  }
  return group_energy(area_.data(), nullptr);
}

double AreaSumTerm::energy_gradient(const Box &box, const double *__restrict x, double *__restrict g) const
{
  const PolygonGroups &P = polygons_;
  Vec3 *grad = grad_.data();
  batch_.evaluate(box, x, area_.data(), grad);
  std::fill(sigma_.begin(), sigma_.end(), 0.0);
  const double e = group_energy(area_.data(), sigma_.data());
  for (int p = 0; p < P.num_polygons(); ++p) {
    const double s = sigma_[p];
    for (int i = P.loop_offsets[p]; i < P.loop_offsets[p + 1]; ++i) add_to(g, P.loop_nodes[i], s * grad[i]);
  }
  return e;
}

} // namespace sf
