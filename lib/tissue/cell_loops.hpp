#pragma once
// Flat index arrays the vertex-model terms iterate over. A group is a cell or one exterior
// polygon. PolygonGroups (energy and gradient) visits every polygon once and sums it into its
// groups; CellLoops (Hessian) gives each group its distinct nodes (the first is the unwrapping
// reference) and its polygons as loops of group-local indices, oriented out of the cell.
#include <array>
#include <vector>

#include "core/box.hpp"
#include "tissue/vertex_mesh.hpp"

namespace sf {

struct CellLoops {
  std::vector<int> node_offsets{0}, nodes; // group -> global node ids
  std::vector<int> face_offsets{0};        // group -> range of faces
  std::vector<int> loop_offsets{0}, loops; // face -> group-local vertex indices
  int max_nodes = 0, max_face = 0;
  int num_groups() const { return static_cast<int>(node_offsets.size()) - 1; }
};

struct PolygonGroups {
  std::vector<int> loop_offsets{0}, loop_nodes; // polygon -> global nodes, in mesh loop order
  std::vector<int> group_offsets{0}, faces;     // group -> its polygons (indices in this set)
  std::vector<double> signs;                    // per group face: +1 loop normal out of the cell
  int max_face = 0;
  int num_polygons() const { return static_cast<int>(loop_offsets.size()) - 1; }
  int num_groups() const { return static_cast<int>(group_offsets.size()) - 1; }
};

PolygonGroups cell_polygon_groups(const VertexMesh &mesh, int node_offset);     // every polygon; one group per cell
// The same groups with the polygons renumbered by vertex count (stable; the faces follow), the
// order FanAreaBatch takes them in; polygon p becomes renumbered[p].
PolygonGroups by_vertex_count(const PolygonGroups &groups, std::vector<int> &renumbered);
CellLoops cell_loops(const VertexMesh &mesh, int node_offset);     // one group per cell
CellLoops exterior_loops(const VertexMesh &mesh, int node_offset); // one group per exterior polygon
// Every unordered pair of distinct nodes that share a group, each once.
std::vector<std::array<int, 2>> group_node_pairs(const CellLoops &loops);

// Positions of m nodes relative to the first one (minimum image in x and y).
inline void unwrap_nodes(const Box &box, const double *x, const int *nodes, int m, Vec3 *u)
{
  const Vec3 ref = load(x, nodes[0]);
  u[0] = Vec3{};
  for (int a = 1; a < m; ++a) u[a] = box.delta(ref, load(x, nodes[a]));
}

} // namespace sf
