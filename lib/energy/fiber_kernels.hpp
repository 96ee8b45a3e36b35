#pragma once
// The spring and bending terms' energy + gradient, chunk by chunk in two passes:
//  1. an element pass, vectorised over the chunk's elements (structure of arrays in and out,
//     no writes shared between elements): each element's energy and the gradient contribution
//     it makes to each of its nodes;
//  2. a scatter of those contributions into the gradient, element by element, in the order a
//     single loop over elements adds them.
// Each node therefore sees the same additions in the same order as in a one-pass scalar loop
// (the element arithmetic is that loop's, operation for operation, with no FMA): the gradient is
// bit-identical to it. The energy is summed in eight fixed lanes per chunk (energy/lane_sum.hpp),
// a few ulps from the one-pass loop's sum and the same on every instruction set.
#include <array>
#include <cstddef>
#include <vector>

#include "core/box.hpp"

namespace sf {

// Elements of R nodes with their node indices as structure of arrays; `roles` is the order in
// which a one-pass loop adds an element's contributions to its nodes.
template <std::size_t R>
struct ElementTable {
  ElementTable(const std::vector<std::array<int, R>> &elements, std::array<int, R> roles);
  std::size_t size() const { return nodes[0].size(); }
  std::array<std::vector<int>, R> nodes;
  std::array<int, R> roles;
};

// Elements per chunk of the element pass (its contributions stay in the L1 cache).
constexpr std::size_t kChunk = 256;

// Scratch of one chunk: component c of the contribution of chunk element e to its role-r node
// at contribution[c][r * count + e].
template <std::size_t R>
struct ElementScratch {
  ElementScratch() { contribution.fill(std::vector<double>(R * kChunk)); }
  std::array<std::vector<double>, 3> contribution;
};

// Springs (i, j), d = minimum image of x_j - x_i: adds k (l - l0)/l d to g on j and minus that on
// i, and returns sum_b (l_b - l0_b)^2.
double spring_pass(const Box &box, const double *x, const ElementTable<2> &springs, const double *rest, double k,
                   ElementScratch<2> &scratch, double *g);
// Triplets (i, j, k): adds the gradient of (K_B/2) (1 + cos theta)^2 on i, k and j to g and returns
// sum_m (1 + cos theta_m)^2.
double bend_pass(const Box &box, const double *x, const ElementTable<3> &triplets, double k, ElementScratch<3> &scratch, double *g);

} // namespace sf
