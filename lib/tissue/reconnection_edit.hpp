#pragma once
// Low-level topology edits used by the reconnections: whole polygon loops replaced at once,
// a polygon appended or removed, a polygon added to / removed from a cell, a vertex removed.
// Removals move the last polygon (vertex) into the freed slot, so only one index is renamed.
// None of these calls build_incidence(); the caller does once all edits are done.
#include <utility>
#include <vector>

#include "tissue/vertex_mesh.hpp"

namespace sf {

// Sets the loops of the listed polygons (each polygon at most once).
void replace_loops(VertexMesh &mesh, const std::vector<std::pair<int, std::vector<int>>> &loops);
void add_polygon_to_cell(VertexMesh &mesh, int cell, int polygon, std::int8_t sign);
// Removes `polygon` from every cell and from the mesh; the last polygon takes its index.
void remove_polygon(VertexMesh &mesh, int polygon);
// Removes a vertex no polygon refers to any more; the last vertex takes its index, in the
// loops and in the positions (3 per vertex). Returns the old index of the moved vertex.
int remove_vertex(VertexMesh &mesh, std::vector<double> &positions, int vertex);

} // namespace sf
