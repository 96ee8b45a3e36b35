#pragma once
// Surface preparation for reconnections. A spheroid cut from a Voronoi tissue has one exterior
// polygon per outside seed, so a boundary cell's outer surface is a patch of several exterior
// polygons joined by edges that no other cell touches, with surface vertices in 3 or 5
// polygons. The reconnection patterns need the generic surface of the vertex models of Okuda
// et al. and Zhang & Schwarz: one exterior polygon per patch, every surface vertex in 6
// polygons (3 cells and the outside). merge_exterior_patches() makes it so:
//   1. each connected patch of exterior polygons of one cell becomes one polygon (its boundary
//      loop, outward of the cell);
//   2. vertices left inside a patch are removed;
//   3. vertices left with two edges (on a patch border) are removed from their loops.
// Positions of the kept vertices are unchanged; E_VM changes slightly (the merged polygon's
// vertex-mean fan differs from the fans of its parts).
#include <string>
#include <vector>

#include "tissue/vertex_mesh.hpp"

namespace sf {

struct SurfaceMergeStats {
  int patches = 0;          // multi-polygon patches merged into one polygon
  int removed_polygons = 0; // polygons merged away
  int removed_vertices = 0;
  int skipped_patches = 0;  // border not a single simple loop, more than 32 vertices, or another polygon's loop: kept as they were
  int kept_two_edge_vertices = 0; // dropping them would leave a polygon with fewer than 3 vertices
};

// Edits mesh and x (3 per vertex) in place; the result is validated (std::logic_error if not valid).
SurfaceMergeStats merge_exterior_patches(VertexMesh &mesh, std::vector<double> &x);

} // namespace sf
