#pragma once
// FIRE's vector passes on one rank's entries (solve/fire.cpp does the reductions over ranks),
// node by node: a node is `block` consecutive entries (3, or 1 where a rank holds partial nodes).
// The sums over nodes run in four interleaved partial sums, node k into sum k mod 4, combined as
// (s0 + s1) + (s2 + s3); each node's own entries are summed in order first. Four independent adds
// instead of one chain make a pass bound by its loads rather than by the add latency, and the
// order is fixed, so the sums are the same on every instruction set.
#include <cstddef>

namespace sf {

// After an evaluation: g . v, g . g, and the nodes moving uphill (g_i . v_i > 0, i.e. F_i . v_i < 0).
struct GradientSums {
  double gv, gg;
  std::size_t uphill;
};
GradientSums gradient_sums(const double *g, const double *v, std::size_t n, int block);

// Semi-implicit Euler velocity update: a node restarts if `uphill` (the whole system) or, with
// `local`, if it moves uphill itself; a restarting node records the half-step undo dx = -dt v / 2
// and its v starts from 0, every other node's dx is 0; then v -= dt g. Returns |v|^2 and adds the
// nodes restarted alone (not by `uphill`) to *restarted.
double velocity_pass(const double *g, double *v, double *dx, std::size_t n, int block, double dt, bool uphill, bool local,
                     std::size_t *restarted);

// Mixing v = (1 - alpha) v - mix g and the step dx += dt v; returns the largest node's |dx|^2.
double mixing_pass(const double *g, double *v, double *dx, std::size_t n, int block, double dt, double alpha, double mix);

} // namespace sf
