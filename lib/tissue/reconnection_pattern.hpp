#pragma once
// The local neighbourhood of a reconnection, found from the polygons around the short edge or
// triangle (never from "the polygon shared by two cells": the outside of the spheroid is not a
// cell). The outside is written -1 wherever a cell index is expected, so an exterior polygon
// has cells {c, -1}. Naming (docs/design/reconnections.md):
//
//   I -> H at edge (a, b): the three polygons P_k around the edge, the other neighbour a_k of a
//   and b_k of b in P_k; the polygon Q_a[m] through a_m, a, a_{m+1} (and Q_b[m] through b) for
//   each pair m = (m, m+1 mod 3); the cell C[m] between P_m and P_{m+1}; the cell A at a's end
//   (bounded by the Q_a) and B at b's end.
//   H -> I at triangle T = (t_0, t_1, t_2) with cells {X, Y}: the polygon P_k through t_k and
//   none of the other triangle vertices, with t_k's neighbours x_k (X side) and y_k (Y side);
//   for triangle edge m = (t_m, t_{m+1}) the polygon Q_X[m] (in X) and Q_Y[m] beside it and the
//   cell C[m] they share.
// A finder returns an empty string when the pattern is the generic one it can transform, or a
// short fixed reason (no indices, so that reasons can be counted) otherwise.
#include <array>
#include <string>
#include <vector>

#include "tissue/vertex_mesh.hpp"

namespace sf {

// For each vertex the polygons containing it (CSR).
struct VertexPolygons {
  std::vector<int> offsets, polygons;
  int count(int v) const { return offsets[v + 1] - offsets[v]; }
  const int *of(int v) const { return polygons.data() + offsets[v]; }
};
VertexPolygons vertex_polygons(const VertexMesh &mesh);

struct EdgePattern {
  int a = -1, b = -1;
  std::array<int, 3> around{}, a_next{}, b_next{}; // P_k, a_k, b_k
  std::array<int, 3> a_caps{}, b_caps{};           // Q_a[m], Q_b[m]
  std::array<int, 3> around_cells{};               // C[m]
  int cell_a = -1, cell_b = -1;                    // A, B (-1: outside)
};

struct TrianglePattern {
  int triangle = -1;
  std::array<int, 3> t{};                          // the triangle's loop
  int cell_x = -1, cell_y = -1;                    // its cells (Y = -1 for an exterior triangle)
  std::array<int, 3> sides{}, x_next{}, y_next{};  // P_k, x_k, y_k
  std::array<int, 3> x_caps{}, y_caps{};           // Q_X[m], Q_Y[m]
  std::array<int, 3> around_cells{};               // C[m]
};

std::string find_edge_pattern(const VertexMesh &mesh, const VertexPolygons &vp, int a, int b, EdgePattern *pattern);
std::string find_triangle_pattern(const VertexMesh &mesh, const VertexPolygons &vp, int triangle, TrianglePattern *pattern);

// Loop helpers shared with the moves.
int loop_index(const VertexMesh &mesh, int p, int v);                  // position of v in p, or -1
std::array<int, 2> loop_neighbours(const VertexMesh &mesh, int p, int v); // {previous, next}
bool loop_has_edge(const VertexMesh &mesh, int p, int u, int v);
int index_of(const std::array<int, 3> &values, int v);                  // or -1

} // namespace sf
