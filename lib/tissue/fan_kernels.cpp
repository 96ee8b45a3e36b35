#include "tissue/fan_kernels.hpp"

#include <algorithm>

namespace sf {

namespace {

// [w]_x, the matrix of v -> w x v (row-major).
void cross_matrix(Vec3 w, double *m)
{
  const double r[9] = {0, -w.z, w.y, w.z, 0, -w.x, -w.y, w.x, 0};
  std::copy(r, r + 9, m);
}

void mat_mul(const double *a, const double *b, double *c)
{
  for (int p = 0; p < 3; ++p)
    for (int q = 0; q < 3; ++q) c[3 * p + q] = a[3 * p] * b[q] + a[3 * p + 1] * b[3 + q] + a[3 * p + 2] * b[6 + q];
}

// Derivatives of one fan triangle (points P0 = c, P1 = u_a, P2 = u_b): gradient g[i] and 3x3
// blocks t[i][j] = d^2 / dP_i dP_j.
struct Triangle {
  Vec3 g[3];
  double t[3][3][9];
};

// Area |n|/2 with n = P0 x P1 + P1 x P2 + P2 x P0: dn/dP_i = [s_i]_x with s_i = P_{i+2} - P_{i+1},
// so g_i = n_hat x s_i / 2 and t_ij = (-[s_i]_x (I - n_hat n_hat^T) [s_j]_x / |n| + S_ij) / 2,
// where S_{i,i+1} = -[n_hat]_x, S_{i+1,i} = [n_hat]_x, S_ii = 0 (from the bilinear P_i x P_{i+1}).
double triangle_area(const Vec3 p[3], Triangle &tr)
{
  const Vec3 nv = cross(p[0], p[1]) + cross(p[1], p[2]) + cross(p[2], p[0]);
  const double len = norm(nv);
  if (len == 0) { // a kink of the area (coincident vertices): zero subgradient and curvature
    tr = Triangle{};
    return 0;
  }
  const Vec3 nh = (1.0 / len) * nv;
  double s[3][9], ps[3][9], nx[9], proj[9];
  for (int p1 = 0; p1 < 3; ++p1)
    for (int q = 0; q < 3; ++q) proj[3 * p1 + q] = (p1 == q ? 1.0 : 0.0) - nh[p1] * nh[q];
  cross_matrix(nh, nx);
  for (int i = 0; i < 3; ++i) {
    const Vec3 si = p[(i + 2) % 3] - p[(i + 1) % 3];
    tr.g[i] = 0.5 * cross(nh, si);
    cross_matrix(si, s[i]);
    mat_mul(proj, s[i], ps[i]);
  }
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double m[9];
      mat_mul(s[i], ps[j], m);
      const double sign = j == (i + 1) % 3 ? -1.0 : (i == (j + 1) % 3 ? 1.0 : 0.0);
      for (int e = 0; e < 9; ++e) tr.t[i][j][e] = 0.5 * (-m[e] / len + sign * nx[e]);
    }
  return 0.5 * len;
}

// Volume P0 . (P1 x P2) / 6: g_i = P_{i+1} x P_{i+2} / 6, t_{i,i+1} = -[P_{i+2}]_x / 6,
// t_{i+1,i} = [P_{i+2}]_x / 6, t_ii = 0.
double triangle_volume(const Vec3 p[3], Triangle &tr)
{
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3, k = (i + 2) % 3;
    tr.g[i] = (1.0 / 6.0) * cross(p[j], p[k]);
    double m[9];
    cross_matrix(p[k], m);
    for (int e = 0; e < 9; ++e) {
      tr.t[i][i][e] = 0;
      tr.t[i][j][e] = -m[e] / 6.0;
      tr.t[j][i][e] = m[e] / 6.0;
    }
  }
  return dot(p[0], cross(p[1], p[2])) / 6.0;
}

// Sums fan-triangle derivatives over the polygon and applies the chain rule through the
// vertex mean c = (1/n) sum u_a: d2/du_a du_b = T_ab + (T_ac + T_cb) / n + T_cc / n^2.
template <class TriangleFn> double fan_hessian(int n, const Vec3 *u, Vec3 *grad, double *hess, TriangleFn tri)
{
  double vc[kMaxPolygonVertices][9] = {}, cv[kMaxPolygonVertices][9] = {}, cc[9] = {};
  Vec3 gc;
  std::fill(hess, hess + 9 * n * n, 0.0);
  std::fill(grad, grad + n, Vec3{});
  const Vec3 c = loop_mean(n, u);
  double value = 0;
  Triangle tr;
  for (int k = 0; k < n; ++k) {
    const int pos[3] = {-1, k, (k + 1) % n}; // -1: the mean
    const Vec3 p[3] = {c, u[pos[1]], u[pos[2]]};
    value += tri(p, tr);
    gc += tr.g[0];
    for (int i = 1; i < 3; ++i) grad[pos[i]] += tr.g[i];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        double *target = i == 0 ? (j == 0 ? cc : cv[pos[j]]) : (j == 0 ? vc[pos[i]] : hess + 9 * (pos[i] * n + pos[j]));
        for (int e = 0; e < 9; ++e) target[e] += tr.t[i][j][e];
      }
  }
  const double inv = 1.0 / n;
  for (int a = 0; a < n; ++a) {
    grad[a] += inv * gc;
    for (int b = 0; b < n; ++b)
      for (int e = 0; e < 9; ++e) hess[9 * (a * n + b) + e] += inv * (vc[a][e] + cv[b][e]) + inv * inv * cc[e];
  }
  return value;
}

} // namespace

double fan_area_hessian(int n, const Vec3 *u, Vec3 *grad, double *hess) { return fan_hessian(n, u, grad, hess, triangle_area); }

double fan_volume_hessian(int n, const Vec3 *u, Vec3 *grad, double *hess) { return fan_hessian(n, u, grad, hess, triangle_volume); }

} // namespace sf
