#pragma once
// The fiber network's stretching and bending in one evaluation. A bending triplet's arms are two
// bonds of its fiber, so each bond's minimum-image vector d_b = x_to - x_from and squared length
// are computed once and the triplets read them instead of gathering and wrapping their nodes.
// Four passes, each vectorised over independent elements (structure of arrays, no writes shared
// between lanes):
//  1. bonds: d_b, |d_b|^2, the stretching energy and its force dE/dd_b;
//  2. triplets: the bending energy and its gradients with respect to the two arm bonds' vectors;
//  3. bonds: each bond's force plus the bending gradients of the (at most two) triplets on it;
//  4. nodes: g_n += sum over the node's bonds of +-dE/dd_b (its own order, fixed at set-up).
// Every element's arithmetic is the separate spring and bend kernels'; the gradient agrees with
// theirs to rounding (the nodes sum in another order), not bit for bit.
#include <array>
#include <vector>

#include "core/box.hpp"

namespace sf {

// The bonds and triplets as index tables for the passes above.
struct FiberTopology {
  // Throws InputError if a triplet (i, j, k) does not have bonds i-j and j-k or a bond is an arm of
  // more than one triplet at the same end.
  FiberTopology(const std::vector<std::array<int, 2>> &bonds, const std::vector<std::array<int, 3>> &triplets);
  std::size_t num_bonds() const { return from.size(); }
  std::size_t num_triplets() const { return arm_a.size(); }

  std::vector<int> from, to; // bond b: d_b = x_to - x_from (minimum image)
  // Triplet (i, j, k): its arms x_i - x_j and x_k - x_j are +-d of bonds arm_a and arm_b, and
  // `orientation` is the product of the two signs (all the bending energy depends on).
  std::vector<int> arm_a, arm_b;
  std::vector<double> orientation;
  // Bond b takes the bending gradient slots at_from[b] and at_to[b] of pass 2's output: slot m
  // is triplet m's arm a, slot T + m its arm b, slot 2T the zero of a bond end without a triplet.
  std::vector<int> at_from, at_to;
  // Nodes with bonds (node_id) and their bonds in CSR: node_id[n] takes sign * force of bond
  // node_bond[e] for e in [node_first[n], node_first[n + 1]), sign +1 at the bond's `to` end.
  std::vector<int> node_id, node_first, node_bond;
  std::vector<double> node_sign;
};

// Per-evaluation arrays of the passes (allocated once).
struct FiberScratch {
  explicit FiberScratch(const FiberTopology &t);
  std::array<std::vector<double>, 3> d, force, arm_gradient;
  std::vector<double> length_squared;
};

struct FiberSums {
  double stretch; // sum_b (l_b - l0_b)^2
  double bend;    // sum_m (1 + cos theta_m)^2
};

// Adds the gradient of (ks/2) sum_b (l_b - l0_b)^2 + (kb/2) sum_m (1 + cos theta_m)^2 to g.
FiberSums fiber_pass(const Box &box, const double *x, const FiberTopology &t, const double *rest, double ks, double kb,
                     FiberScratch &s, double *g);

} // namespace sf
