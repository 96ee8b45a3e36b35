#pragma once
// Box::delta's minimum image written as selects, for the vectorised kernels (compiled with
// -fno-trapping-math so that the selects if-convert): d - 0.0 == d exactly (also for -0.0), and
// at most one of the two shifts applies, so the values are Box::wrap's bit for bit.
#include <cmath>

#include "core/box.hpp"

namespace sf {

struct ImageWrap {
  double half, side, half_z, side_z; // z never shifts unless the box is periodic in z
  explicit ImageWrap(const Box &box)
    : half(0.5 * box.L), side(box.L), half_z(box.periodic_z ? 0.5 * box.L : INFINITY), side_z(box.periodic_z ? box.L : 0.0)
  {
  }
  static double wrap(double d, double half, double side)
  {
    d -= d > half ? side : 0.0;
    d -= d < -half ? -side : 0.0;
    return d;
  }
  double x(double d) const { return wrap(d, half, side); }
  double y(double d) const { return wrap(d, half, side); }
  double z(double d) const { return wrap(d, half_z, side_z); }
};

} // namespace sf
