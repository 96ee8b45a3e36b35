#pragma once
// Plate-to-plate fibers: straight (0, s, 1) lattice lines that run unbroken from the fixed
// layer z = -H/2 to z = +H/2. The yz shear stretches the s = +1 ones at first order whatever
// the free nodes do, so each adds a fixed amount to the modulus (docs/design/network.md).
#include "network/fiber_network.hpp"

namespace sf {

struct PlateToPlateLines {
  int stretched = 0;  // N_+: lines along (0, 1, 1), lengthened by positive shear
  int shortened = 0;  // N_-: lines along (0, -1, 1)
};

PlateToPlateLines count_plate_to_plate_lines(const FiberNetwork &net);

} // namespace sf
