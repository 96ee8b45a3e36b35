#pragma once
// Diluted phantom FCC fiber network (paper, Methods "Disordered fiber network").
//
// Lattice decision: sites at odd integer coordinates -(L/2-1) ... L/2-1 (cubic constant 4,
// nearest-neighbour bond 2 sqrt 2). For L = 32 this is -15 ... 15: x and y wrap with period L
// and the fixed layers are the sites with z = +-15 (H = L - 2 = 30).
#include <cstdint>
#include <functional>
#include <string>

#include "network/fiber_network.hpp"

namespace sf {

// How the straight lattice lines (fibers) are treated besides dilution (docs/design/network.md).
enum class FiberConstruction {
  Literal,       // dilution only: lines may run unbroken from plate to plate or around x-y
  CutEveryFiber, // one random bond of every lattice line removed before dilution
  // The authors' generator: the lattice periodic in x, y and z is diluted, every line left
  // complete (a closed loop, no end) loses one uniformly chosen bond, then the bonds across
  // the z boundary are dropped for the slab.
  LoopCut,
};
// The option value naming a construction (-network_construction).
const char *construction_name(FiberConstruction c);

struct FccParams {
  double L = 32.0;     // box side; a multiple of 4 so the FCC parity survives the wrap
  double p = 0.91;     // bond retention probability, in (0, 1]
  std::uint64_t seed = 1;
  FiberConstruction construction = FiberConstruction::Literal;
  // LoopCut only: sites for which this is true count as removed before the loops are found
  // (the cavities-first order: a line through a hole has an end and is not cut). Empty: the
  // loops are cut on the whole lattice, so the cavities carved afterwards leave every other
  // bond as in the intact network of the same seed.
  std::function<bool(Vec3)> hole;
};

// The six fiber axes through a site, in lattice units (one step = 2 in coordinates).
inline constexpr int kFccAxes[6][3] = {{1, 1, 0}, {1, -1, 0}, {1, 0, 1}, {1, 0, -1}, {0, 1, 1}, {0, 1, -1}};

// Builds the network: at each site the six axes are paired at random into three phantom
// nodes; each bond is kept with probability p; bonds do not continue beyond the fixed layers;
// the construction then cuts lines as described above. The draws of the literal network come
// first and from the same stream in every construction, so the constructions differ only by
// the bonds they cut.
FiberNetwork build_fcc_network(const FccParams &params);

} // namespace sf
