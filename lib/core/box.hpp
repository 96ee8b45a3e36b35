#pragma once
// Simulation box: periodic in x and y with side L, bounded (not periodic) in z; a bulk tissue
// (no fixed layers) is periodic in z too, with the same side.
#include "core/vec3.hpp"

namespace sf {

struct Box {
  double L = 32.0;     // periodic side length in x and y
  double H = 30.0;     // separation of the fixed layers (z = -H/2 and z = +H/2)
  bool periodic_z = false; // a cube of side L periodic in all three directions (H unused)

  // Minimum-image difference b - a in x and y (and z when periodic_z). Valid while every true separation is
  // below 1.5 L (one wrap), which holds for bonds, cells and linkers; a branch is cheaper
  // than rounding here and is almost never taken.
  Vec3 delta(Vec3 a, Vec3 b) const
  {
    Vec3 d = b - a;
    d.x = wrap(d.x);
    d.y = wrap(d.y);
    if (periodic_z) d.z = wrap(d.z);
    return d;
  }
  double wrap(double d) const
  {
    const double half = 0.5 * L;
    if (d > half) return d - L;
    if (d < -half) return d + L;
    return d;
  }
  double norm_volume() const { return H * H * H; } // V_norm = H^3 = 27000 for H = 30
};

} // namespace sf
