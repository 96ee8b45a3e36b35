#pragma once
// Geometry of one polygon as a fan of triangles (c, u_k, u_k+1) around its vertex mean c:
// area = sum |(u_k - c) x (u_k+1 - c)| / 2, and the divergence-theorem volume contribution
// sum c . (u_k x u_k+1) / 6 (coordinates relative to the cell's reference vertex; the loop's
// right-hand normal points out of the cell). A polygon is its n vertex positions u[0..n) in loop
// order; the triangles are visited as (u_{n-1}, u_0), (u_0, u_1), ...
// Derivations in docs/design/tissue.md.
#include "core/vec3.hpp"

namespace sf {

// Largest polygon the terms accept (per-polygon scratch lives on the stack).
constexpr int kMaxPolygonVertices = 32;

inline Vec3 loop_mean(int n, const Vec3 *u)
{
  Vec3 c;
  for (int k = 0; k < n; ++k) c += u[k];
  return (1.0 / n) * c;
}

inline double fan_area(int n, const Vec3 *u)
{
  const Vec3 c = loop_mean(n, u);
  double a = 0;
  for (int k = 0, i = n - 1; k < n; i = k++) a += norm(cross(u[i] - c, u[k] - c));
  return 0.5 * a;
}

inline double fan_volume(int n, const Vec3 *u)
{
  const Vec3 c = loop_mean(n, u);
  double v = 0;
  for (int k = 0, i = n - 1; k < n; i = k++) v += dot(c, cross(u[i], u[k]));
  return v / 6.0;
}

// Value, gradient grad[a] and Hessian hess[(a * n + b) * 9 + 3 p + q] = d^2 / du_a,p du_b,q
// (both overwritten) of the fan area / volume contribution.
double fan_area_hessian(int n, const Vec3 *u, Vec3 *grad, double *hess);
double fan_volume_hessian(int n, const Vec3 *u, Vec3 *grad, double *hess);

} // namespace sf
