#pragma once
// Symmetric 3x3 tensors: outer products and eigenvalues (closed form, trigonometric).
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "core/vec3.hpp"

namespace sf {

using Sym3 = std::array<double, 9>; // row-major, kept symmetric

inline void add_outer(Sym3 &t, double w, Vec3 a, Vec3 b)
{
  for (int p = 0; p < 3; ++p)
    for (int q = 0; q < 3; ++q) t[3 * p + q] += w * a[p] * b[q];
}

// Eigenvalues in ascending order (Smith 1961: shift by the mean, then a trigonometric solution
// of the characteristic cubic; exact for diagonal input).
inline std::array<double, 3> sym3_eigenvalues(const Sym3 &t)
{
  const double off = t[1] * t[1] + t[2] * t[2] + t[5] * t[5];
  if (off == 0.0) {
    std::array<double, 3> d{t[0], t[4], t[8]};
    std::sort(d.begin(), d.end());
    return d;
  }
  const double m = (t[0] + t[4] + t[8]) / 3.0;
  const double a = t[0] - m, b = t[4] - m, c = t[8] - m;
  const double p = std::sqrt((a * a + b * b + c * c + 2.0 * off) / 6.0);
  // det((t - m I) / p) / 2, clamped against rounding
  const double det = a * (b * c - t[5] * t[5]) - t[1] * (t[1] * c - t[5] * t[2]) + t[2] * (t[1] * t[5] - b * t[2]);
  const double r = std::clamp(det / (2.0 * p * p * p), -1.0, 1.0);
  const double phi = std::acos(r) / 3.0;
  const double hi = m + 2.0 * p * std::cos(phi);
  const double lo = m + 2.0 * p * std::cos(phi + 2.0 * std::numbers::pi / 3.0);
  return {lo, 3.0 * m - hi - lo, hi};
}

} // namespace sf
