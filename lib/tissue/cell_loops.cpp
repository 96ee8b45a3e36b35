#include "tissue/cell_loops.hpp"

#include <algorithm>

namespace sf {

namespace {

// Appends one group made of the given (polygon, sign) faces of the mesh.
void append_group(CellLoops &g, const VertexMesh &mesh, int node_offset, const int *polygons, const std::int8_t *signs,
                  int count)
{
  const int first = static_cast<int>(g.nodes.size());
  for (int f = 0; f < count; ++f) {
    const int p = polygons[f], n = mesh.polygon_size(p), *loop = mesh.polygon_loop(p);
    for (int k = 0; k < n; ++k) {
      const int v = node_offset + loop[signs[f] > 0 ? k : n - 1 - k];
      auto at = std::find(g.nodes.begin() + first, g.nodes.end(), v);
      if (at == g.nodes.end()) at = g.nodes.insert(g.nodes.end(), v);
      g.loops.push_back(static_cast<int>(at - g.nodes.begin()) - first);
    }
    g.loop_offsets.push_back(static_cast<int>(g.loops.size()));
    g.max_face = std::max(g.max_face, n);
  }
  g.node_offsets.push_back(static_cast<int>(g.nodes.size()));
  g.face_offsets.push_back(static_cast<int>(g.loop_offsets.size()) - 1);
  g.max_nodes = std::max(g.max_nodes, static_cast<int>(g.nodes.size()) - first);
}

void append_polygon(PolygonGroups &g, const VertexMesh &mesh, int node_offset, int p)
{
  for (int k = 0; k < mesh.polygon_size(p); ++k) g.loop_nodes.push_back(node_offset + mesh.polygon_loop(p)[k]);
  g.loop_offsets.push_back(static_cast<int>(g.loop_nodes.size()));
  g.max_face = std::max(g.max_face, mesh.polygon_size(p));
}

} // namespace

CellLoops cell_loops(const VertexMesh &mesh, int node_offset)
{
  CellLoops g;
  for (int c = 0; c < mesh.num_cells(); ++c)
    append_group(g, mesh, node_offset, mesh.cell_polygons.data() + mesh.cell_offsets[c], mesh.cell_signs.data() + mesh.cell_offsets[c],
                 mesh.cell_size(c));
  return g;
}

CellLoops exterior_loops(const VertexMesh &mesh, int node_offset)
{
  CellLoops g;
  const std::int8_t plus = 1;
  for (int p = 0; p < mesh.num_polygons(); ++p)
    if (mesh.exterior[p]) append_group(g, mesh, node_offset, &p, &plus, 1);
  return g;
}

PolygonGroups cell_polygon_groups(const VertexMesh &mesh, int node_offset)
{
  PolygonGroups g;
  for (int p = 0; p < mesh.num_polygons(); ++p) append_polygon(g, mesh, node_offset, p);
  g.faces = mesh.cell_polygons;
  g.signs.assign(mesh.cell_signs.begin(), mesh.cell_signs.end());
  g.group_offsets = mesh.cell_offsets;
  return g;
}

PolygonGroups by_vertex_count(const PolygonGroups &groups, std::vector<int> &renumbered)
{
  // A counting sort (vertex counts are small): polygons of one count keep their order. The term
  // is rebuilt after every reconnection, so this runs thousands of times in a set-up.
  const int np = groups.num_polygons();
  const auto size = [&](int p) { return groups.loop_offsets[p + 1] - groups.loop_offsets[p]; };
  int largest = 0;
  for (int p = 0; p < np; ++p) largest = std::max(largest, size(p));
  std::vector<int> first(largest + 2, 0); // count -> its first new number
  for (int p = 0; p < np; ++p) ++first[size(p) + 1];
  for (int n = 1; n <= largest + 1; ++n) first[n] += first[n - 1];
  renumbered.resize(np);
  for (int p = 0; p < np; ++p) renumbered[p] = first[size(p)]++;
  std::vector<int> original(np); // new number -> polygon
  for (int p = 0; p < np; ++p) original[renumbered[p]] = p;
  PolygonGroups sorted = groups;
  sorted.loop_nodes.clear();
  for (int i = 0; i < np; ++i) {
    const int p = original[i];
    sorted.loop_nodes.insert(sorted.loop_nodes.end(), groups.loop_nodes.begin() + groups.loop_offsets[p],
                             groups.loop_nodes.begin() + groups.loop_offsets[p + 1]);
    sorted.loop_offsets[i + 1] = static_cast<int>(sorted.loop_nodes.size());
  }
  for (int &f : sorted.faces) f = renumbered[f];
  return sorted;
}

std::vector<std::array<int, 2>> group_node_pairs(const CellLoops &loops)
{
  std::vector<std::array<int, 2>> pairs;
  for (int j = 0; j < loops.num_groups(); ++j)
    for (int a = loops.node_offsets[j]; a < loops.node_offsets[j + 1]; ++a)
      for (int b = a + 1; b < loops.node_offsets[j + 1]; ++b)
        pairs.push_back({std::min(loops.nodes[a], loops.nodes[b]), std::max(loops.nodes[a], loops.nodes[b])});
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  return pairs;
}

} // namespace sf
