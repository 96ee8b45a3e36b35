#pragma once
// Polygon and cell geometry of a VertexMesh at node-indexed positions x (vertex v is node
// node_offset + v). Coordinates are unwrapped with Box::delta relative to a reference vertex
// (the polygon's first vertex; the first vertex of the cell's first polygon), so polygons and
// cells that cross the periodic x/y boundary are measured whole.
#include "core/box.hpp"
#include "tissue/vertex_mesh.hpp"

namespace sf {

struct MeshPositions {
  const VertexMesh &mesh;
  const Box &box;
  const double *x;
  int node_offset = 0;
};

Vec3 polygon_centroid(const MeshPositions &m, int p); // vertex mean (unwrapped next to vertex 0)
double polygon_area(const MeshPositions &m, int p);   // fan triangles around the centroid
double cell_area(const MeshPositions &m, int c);
double cell_volume(const MeshPositions &m, int c);    // divergence theorem over the outward fans
Vec3 cell_vertex_mean(const MeshPositions &m, int c);  // each vertex once, unwrapped next to the reference
inline double shape_index(double area, double volume) { return area / std::cbrt(volume * volume); }

} // namespace sf
