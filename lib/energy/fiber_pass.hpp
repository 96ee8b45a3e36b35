#pragma once
// The fiber network's stretching and bending in one evaluation. A bending triplet's arms are two
// bonds of its fiber, so the bonds are laid out fiber by fiber: the triplets chain them into
// fibers, and each fiber's bonds are consecutive and oriented along it, so that a triplet is two
// neighbouring bonds k and k + 1 (its arms -d_k and d_{k+1}) and every pass reads consecutive
// entries. Each bond's minimum-image vector d_k = x_to - x_from and squared length are computed once.
// Four passes, each vectorised over independent elements (structure of arrays, no writes shared
// between lanes):
//  1. bonds: d_k, |d_k|^2, the stretching energy and its force dE/dd_k;
//  2. neighbouring bond pairs (k, k + 1) that are a triplet: the bending energy and its gradients
//     with respect to the two bonds' vectors (a closed fiber's one closing triplet, whose bonds
//     are the fiber's last and first, is taken after the pairs);
//  3. bonds: each bond's force plus the bending gradients of the (at most two) triplets on it;
//  4. nodes: g_n += sum over the node's bonds of +-dE/dd_k (its own order, fixed at set-up).
// Every element's arithmetic is the separate spring and bend kernels' (a bond's vector is theirs
// or its exact negative); the gradient agrees with theirs to rounding (the nodes sum in another
// order), not bit for bit.
#include <array>
#include <vector>

#include "core/box.hpp"

namespace sf {

// The bonds in fiber order and the triplets as links between them, for the passes above.
struct FiberTopology {
  // Throws InputError if a triplet (i, j, k) does not have bonds i-j and j-k or a bond is an arm of
  // more than one triplet at the same end.
  FiberTopology(const std::vector<std::array<int, 2>> &bonds, const std::vector<std::array<int, 3>> &triplets);
  std::size_t num_bonds() const { return from.size(); }
  std::size_t num_triplets() const { return triplet_count; }

  // Bond k (fiber order) is the caller's bond bond_of[k], from node from[k] to node to[k]
  // (d_k = x_to - x_from, minimum image), oriented along its fiber: bond k + 1 of the same fiber
  // starts where bond k ends.
  std::vector<int> from, to, bond_of;
  // linked[k] != 0: bonds k and k + 1 are the arms of a triplet at node to[k] (k < bonds - 1).
  std::vector<double> linked;
  // The closing triplets of closed fibers: bonds closing_last[c] and closing_first[c], at node
  // to[closing_last[c]] == from[closing_first[c]].
  std::vector<int> closing_last, closing_first;
  // Nodes with bonds (node_id) and their bonds in CSR: node_id[n] takes sign * force of bond
  // node_bond[e] for e in [node_first[n], node_first[n + 1]), sign +1 at the bond's `to` end.
  std::vector<int> node_id, node_first, node_bond;
  std::vector<double> node_sign;
  std::size_t triplet_count = 0;
};

// Per-evaluation arrays of the passes (allocated once). Pair k's bending gradient with respect to
// d_k is ahead[k] and with respect to d_{k+1} is behind[k + 1], so that bond k sums
// ahead[k] + behind[k] (behind[0] and ahead[bonds - 1] stay 0).
struct FiberScratch {
  explicit FiberScratch(const FiberTopology &t);
  std::array<std::vector<double>, 3> d, force, ahead, behind;
  std::vector<double> length_squared;
};

struct FiberSums {
  double stretch; // sum_b (l_b - l0)^2
  double bend;    // sum_m (1 + cos theta_m)^2
};

// Adds the gradient of (ks/2) sum_b (l_b - l0)^2 + (kb/2) sum_m (1 + cos theta_m)^2 to g.
FiberSums fiber_pass(const Box &box, const double *x, const FiberTopology &t, double rest, double ks, double kb, FiberScratch &s,
                     double *g);

} // namespace sf
