#pragma once
// The spring and bending terms' energy + gradient in two passes, both free of writes shared
// between iterations:
//  1. an element pass, vectorised over elements (structure of arrays in and out): each
//     element's energy and the gradient contribution it makes to each of its nodes;
//  2. a node pass that adds every node's contributions into the gradient, in the order a
//     single loop over elements would have added them.
// Each node therefore sees the same additions in the same order as in a one-pass scalar loop
// (the element arithmetic is that loop's, operation for operation, with no FMA): the gradient is
// bit-identical to it. The energy is summed in the vector lanes' order (a few ulps apart).
#include <array>
#include <cstddef>
#include <vector>

#include "core/box.hpp"

namespace sf {

// Elements of R nodes with their node indices as structure of arrays, and the node-centred
// incidence: for node n, codes[offsets[n] .. offsets[n + 1]) are r * size + e for the elements e
// touching n (as role r), in element order. `roles` gives the order in which a one-pass loop
// adds an element's contributions to its nodes.
template <std::size_t R>
struct ElementTable {
  ElementTable(const std::vector<std::array<int, R>> &elements, std::array<int, R> roles);
  std::size_t size() const { return nodes[0].size(); }
  std::array<std::vector<int>, R> nodes;
  std::vector<int> offsets, codes;
};

// Scratch of one term's passes: component c of the contribution of element e to its role-r
// node at contribution[c][r * size + e].
template <std::size_t R>
struct ElementScratch {
  explicit ElementScratch(std::size_t size) { contribution.fill(std::vector<double>(R * size)); }
  std::array<std::vector<double>, 3> contribution;
};

// sum_b (l_b - l0_b)^2 for springs (i, j) (d = minimum image of x_j - x_i), and k (l - l0)/l d
// into the scratch: -that on i (role 0), +that on j (role 1).
double spring_pass(const Box &box, const double *x, const ElementTable<2> &springs, const double *rest, double k,
                   ElementScratch<2> &scratch);
// sum_m (1 + cos theta_m)^2 for triplets (i, j, k) and the gradient of (K_B/2) (1 + cos theta)^2 on
// i (role 0), j (role 1) and k (role 2) into the scratch.
double bend_pass(const Box &box, const double *x, const ElementTable<3> &triplets, double k, ElementScratch<3> &scratch);
// g[node] += its contributions, node by node in element order.
template <std::size_t R>
void add_contributions(const ElementTable<R> &table, const ElementScratch<R> &scratch, double *g);

} // namespace sf
