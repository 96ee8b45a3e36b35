#include "tissue/group_hessian.hpp"

#include <algorithm>

#include "core/error.hpp"
#include "tissue/fan_kernels.hpp"

namespace sf {

GroupHessian::GroupHessian(const char *term, CellLoops loops, FanQuantity quantity, GroupPenalty penalty)
  : loops_(std::move(loops)), quantity_(quantity), penalty_(penalty)
{
  if (const int n = loops_.max_face; n > kMaxPolygonVertices)
    throw InputError(std::string(term) + ": a polygon has " + std::to_string(n) + " vertices (at most " +
                     std::to_string(kMaxPolygonVertices) + " supported)");
  const std::size_t m = loops_.max_nodes, f = loops_.max_face;
  u_.resize(m);
  gl_.resize(m);
  face_grad_.resize(f);
  group_hess_.resize(9 * m * m);
  face_hess_.resize(9 * f * f);
}

void GroupHessian::coupled_nodes(std::vector<std::array<int, 2>> &pairs) const
{
  const auto own = group_node_pairs(loops_);
  pairs.insert(pairs.end(), own.begin(), own.end());
}

void GroupHessian::add_hessian(const Box &box, const double *x, HessianSink &sink) const
{
  const CellLoops &L = loops_;
  const auto fan_hessian = quantity_ == FanQuantity::Area ? fan_area_hessian : fan_volume_hessian;
  Vec3 *u = u_.data(), *gl = gl_.data(), *fg = face_grad_.data();
  double *H = group_hess_.data(), *fh = face_hess_.data();
  Vec3 pu[kMaxPolygonVertices];
  double block[9];
  for (int j = 0; j < L.num_groups(); ++j) {
    const int *nodes = L.nodes.data() + L.node_offsets[j];
    const int m = L.node_offsets[j + 1] - L.node_offsets[j];
    unwrap_nodes(box, x, nodes, m, u);
    std::fill(gl, gl + m, Vec3{});
    std::fill(H, H + 9 * m * m, 0.0);
    double q = 0;
    for (int f = L.face_offsets[j]; f < L.face_offsets[j + 1]; ++f) {
      const int *loop = L.loops.data() + L.loop_offsets[f], n = L.loop_offsets[f + 1] - L.loop_offsets[f];
      for (int a = 0; a < n; ++a) pu[a] = u[loop[a]];
      q += fan_hessian(n, pu, fg, fh);
      for (int a = 0; a < n; ++a) {
        gl[loop[a]] += fg[a];
        for (int b = 0; b < n; ++b) {
          double *target = H + 9 * (loop[a] * m + loop[b]);
          for (int e = 0; e < 9; ++e) target[e] += fh[9 * (a * n + b) + e];
        }
      }
    }
    const double d1 = penalty_.first(q), d2 = penalty_.second();
    for (int a = 0; a < m; ++a)
      for (int b = 0; b < m; ++b) {
        // Lower blocks are the transposes of the upper ones and diagonal blocks are
        // symmetrised, so the assembled matrix is exactly symmetric.
        const double *h = H + 9 * (a <= b ? a * m + b : b * m + a);
        for (int p = 0; p < 3; ++p)
          for (int r = 0; r < 3; ++r) {
            const double hpr = a < b ? h[3 * p + r] : (a > b ? h[3 * r + p] : 0.5 * (h[3 * p + r] + h[3 * r + p]));
            block[3 * p + r] = d2 * (gl[a][p] * gl[b][r]) + d1 * hpr;
          }
        sink.add(nodes[a], nodes[b], block);
      }
  }
}

} // namespace sf
