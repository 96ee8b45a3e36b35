#include "tissue/volume_sum_term.hpp"

#include <algorithm>

#include "tissue/fan_kernels.hpp"

namespace sf {

VolumeSumTerm::VolumeSumTerm(std::string name, CellLoops loops, PolygonGroups polygons, GroupPenalty penalty)
  : GroupSumTerm(std::move(name), std::move(loops), FanQuantity::Volume, penalty, polygons.max_face), polygons_(std::move(polygons)),
    mean_(polygons_.num_polygons()), area_vector_(polygons_.num_polygons()), weight_(polygons_.num_polygons()),
    sigma_(polygons_.num_polygons()), unwrapped_(polygons_.loop_nodes.size()), offsets_(polygons_.faces.size())
{
  for (int j = 0; j < polygons_.num_groups(); ++j)
    reference_.push_back(polygons_.loop_nodes[polygons_.loop_offsets[polygons_.faces[polygons_.group_offsets[j]]]]);
}

void VolumeSumTerm::polygon_moments(const Box &box, const double *x) const
{
  const PolygonGroups &P = polygons_;
  for (int p = 0; p < P.num_polygons(); ++p) {
    const int n = P.loop_offsets[p + 1] - P.loop_offsets[p];
    Vec3 *u = unwrapped_.data() + P.loop_offsets[p];
    unwrap_nodes(box, x, P.loop_nodes.data() + P.loop_offsets[p], n, u);
    Vec3 c, s;
    for (int k = 0, i = n - 1; k < n; i = k++) {
      c += u[k];
      s += cross(u[i], u[k]);
    }
    mean_[p] = (1.0 / n) * c;
    area_vector_[p] = 0.5 * s;
  }
}

double VolumeSumTerm::group_volume(const Box &box, const double *x, int j) const
{
  const PolygonGroups &P = polygons_;
  const Vec3 r = load(x, reference_[j]);
  double v = 0;
  for (int i = P.group_offsets[j]; i < P.group_offsets[j + 1]; ++i) {
    offsets_[i] = offset(box, x, r, P.faces[i]);
    v += P.signs[i] * dot(offsets_[i], area_vector_[P.faces[i]]);
  }
  return v / 3.0;
}

double VolumeSumTerm::energy(const Box &box, const double *x) const
{
  polygon_moments(box, x);
  const PolygonGroups &P = polygons_;
  double e = 0;
  for (int j = 0; j < P.num_groups(); ++j) e += penalty().value(group_volume(box, x, j));
  return e;
}

// dV_j/du_k for vertex k of polygon p (sign s): (s/3) [S_p / n + (u_k+1 - u_k-1) x (c_p - r_j) / 2]
// (dV_j/dr_j = -(1/3) sum_p s_p S_p = 0 for a closed cell). Summed over the groups of p with
// weights f'(V_j): sigma_p = sum s f', w_p = sum s f' (c_p - r_j).
double VolumeSumTerm::energy_gradient(const Box &box, const double *__restrict x, double *__restrict g) const
{
  polygon_moments(box, x);
  const PolygonGroups &P = polygons_;
  std::fill(sigma_.begin(), sigma_.end(), 0.0);
  std::fill(weight_.begin(), weight_.end(), Vec3{});
  double e = 0;
  for (int j = 0; j < P.num_groups(); ++j) {
    const double v = group_volume(box, x, j);
    e += penalty().value(v);
    const double d = penalty().first(v);
    for (int i = P.group_offsets[j]; i < P.group_offsets[j + 1]; ++i) {
      const int p = P.faces[i];
      const double w = P.signs[i] * d;
      sigma_[p] += w;
      weight_[p] += w * offsets_[i];
    }
  }
  for (int p = 0; p < P.num_polygons(); ++p) {
    const int begin = P.loop_offsets[p], n = P.loop_offsets[p + 1] - begin;
    const int *nodes = P.loop_nodes.data() + begin;
    const Vec3 *u = unwrapped_.data() + begin;
    const Vec3 share = (sigma_[p] / (3.0 * n)) * area_vector_[p], w = (1.0 / 6.0) * weight_[p];
    for (int k = 0; k < n; ++k) add_to(g, nodes[k], share + cross(u[k + 1 < n ? k + 1 : 0] - u[k > 0 ? k - 1 : n - 1], w));
  }
  return e;
}

} // namespace sf
