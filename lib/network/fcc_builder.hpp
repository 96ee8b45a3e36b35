#pragma once
// Diluted phantom FCC fiber network (paper, Methods "Disordered fiber network").
//
// Lattice decision: sites at odd integer coordinates -(L/2-1) ... L/2-1 (cubic constant 4,
// nearest-neighbour bond 2 sqrt 2). For L = 32 this is -15 ... 15: x and y wrap with period L
// and the fixed layers are the sites with z = +-15 (H = L - 2 = 30).
#include <cstdint>

#include "network/fiber_network.hpp"

namespace sf {

struct FccParams {
  double L = 32.0;     // box side; a multiple of 4 so the FCC parity survives the wrap
  double p = 0.91;     // bond retention probability, in (0, 1]
  std::uint64_t seed = 1;
  // Cut every fiber (a straight lattice line) at one random bond before dilution, so that no
  // fiber runs unbroken from one fixed layer to the other or around the periodic box (the
  // treatment of system-spanning fibers in Broedersz et al. 2011 and Licup et al. 2015).
  bool cut_fibers = false;
};

// The six fiber axes through a site, in lattice units (one step = 2 in coordinates).
inline constexpr int kFccAxes[6][3] = {{1, 1, 0}, {1, -1, 0}, {1, 0, 1}, {1, 0, -1}, {0, 1, 1}, {0, 1, -1}};

// Builds the network: at each site the six axes are paired at random into three phantom
// nodes; each bond is kept with probability p; bonds do not continue beyond the fixed layers;
// with cut_fibers, one random bond of every lattice line is removed as well.
FiberNetwork build_fcc_network(const FccParams &params);

} // namespace sf
