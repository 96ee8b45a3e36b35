#pragma once
// The two reversible reconnections on a found pattern (reconnection_pattern.hpp). Both edit
// the mesh and the positions (3 per vertex, vertex v at x[3v]) and refresh the incidence; they
// do not validate. New elements get length `new_length`: the triangle of an I->H is equilateral
// with that side, centred on the old edge's midpoint and perpendicular to it; the edge of an
// H->I passes through the triangle's centroid along its normal.
#include <string>
#include <vector>

#include "core/box.hpp"
#include "tissue/reconnection_pattern.hpp"

namespace sf {

// Edge (a, b) -> triangle between A and B. Vertices a and b become two triangle vertices, one
// vertex is appended. Returns the triangle's polygon index, or -1 with `reason` set (mesh
// untouched) when the orientations around the edge do not close a triangle.
int apply_i_to_h(const Box &box, const EdgePattern &pattern, double new_length, VertexMesh &mesh, std::vector<double> &x,
                 std::string *reason);

// Triangle -> edge between the cells around it. t_0 and t_1 become the edge's ends (on the X and
// Y side), t_2 is removed (the last vertex takes its index) and so is the triangle (the last
// polygon takes its index). Returns the old index of the vertex that moved into t_2's slot.
int apply_h_to_i(const Box &box, const TrianglePattern &pattern, double new_length, VertexMesh &mesh, std::vector<double> &x);

// Removes a vertex with two edges (u - v - w in every polygon through it) from its loops, so
// that u - w becomes one edge; cells and their neighbours do not change. Returns the old index
// of the vertex that moved into v's slot, or -1 with `reason` set (mesh untouched) when v has
// other than two neighbours or a polygon through it is a triangle.
int dissolve_vertex(const VertexPolygons &vp, int v, VertexMesh &mesh, std::vector<double> &x, std::string *reason);

} // namespace sf
