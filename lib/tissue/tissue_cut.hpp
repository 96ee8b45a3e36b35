#pragma once
// A spheroid cut from a bulk tissue (paper: "cutting a spherical cellular aggregate from a bulk
// confluent tissue"): the cells whose vertex mean lies within `radius` of `from` are kept, the
// polygons they shared with removed cells become exterior, and the kept vertices are placed at
// their minimum image around `from`, shifted to `to`. Nothing else changes: the kept cells keep
// their shapes, volumes and areas exactly. Recipe in docs/design/tissue.md ("Cut from a relaxed bulk").
#include <vector>

#include "core/box.hpp"
#include "tissue/vertex_mesh.hpp"

namespace sf {

// Appends the cut piece's vertices, polygons and cells to `out` (positions, 3 per vertex, to
// out_x; fresh polygon ids) and returns the bulk cell each appended cell was. The caller builds
// out's incidence. Throws InputError when no cell is kept or when the piece does not fit in half
// the box (a kept vertex is L/2 or more from `from` along an axis: it would touch its own image).
std::vector<int> append_sphere_cut(const Box &box, const VertexMesh &mesh, const std::vector<double> &x, Vec3 from, double radius,
                                   Vec3 to, VertexMesh &out, std::vector<double> &out_x);

} // namespace sf
