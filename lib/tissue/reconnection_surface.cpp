#include "tissue/reconnection_surface.hpp"

#include <algorithm>
#include <array>
#include <numeric>
#include <stdexcept>

#include "tissue/fan_kernels.hpp"

namespace sf {

namespace {

int find_root(std::vector<int> &parent, int i)
{
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

// The border of a patch (polygons with signs, all of one cell) as one loop outward of the
// cell, or empty when the border is not a single simple cycle.
std::vector<int> patch_border(const VertexMesh &mesh, const std::vector<std::pair<int, int>> &patch)
{
  std::vector<std::array<int, 2>> directed;
  for (const auto &[p, sign] : patch) {
    const int n = mesh.polygon_size(p), *loop = mesh.polygon_loop(p);
    for (int k = 0; k < n; ++k) {
      const int u = loop[k], v = loop[(k + 1) % n];
      directed.push_back(sign > 0 ? std::array<int, 2>{u, v} : std::array<int, 2>{v, u});
    }
  }
  std::sort(directed.begin(), directed.end());
  std::vector<std::array<int, 2>> border;
  for (const auto &d : directed)
    if (!std::binary_search(directed.begin(), directed.end(), std::array<int, 2>{d[1], d[0]})) border.push_back(d);
  if (border.size() < 3) return {};
  for (std::size_t i = 1; i < border.size(); ++i)
    if (border[i][0] == border[i - 1][0]) return {}; // a vertex twice on the border
  std::vector<int> loop{border[0][0]};
  for (std::size_t step = 0; step < border.size(); ++step) {
    const auto it = std::lower_bound(border.begin(), border.end(), std::array<int, 2>{loop.back(), -1});
    if (it == border.end() || (*it)[0] != loop.back()) return {};
    if ((*it)[1] == loop.front()) break;
    loop.push_back((*it)[1]);
  }
  return loop.size() == border.size() ? loop : std::vector<int>{};
}

// Whether a patch's border is the loop of another polygon of its cell: merged, the patch would
// lie on that polygon and flatten the cell (a cell joined to the rest by one face).
bool bounds_another_polygon(const VertexMesh &mesh, const std::vector<std::pair<int, int>> &patch, std::vector<int> border)
{
  std::sort(border.begin(), border.end());
  const int cell = mesh.polygon_cells[patch[0].first][0];
  for (int i = mesh.cell_offsets[cell]; i < mesh.cell_offsets[cell + 1]; ++i) {
    const int p = mesh.cell_polygons[i];
    if (mesh.exterior[p] || mesh.polygon_size(p) != static_cast<int>(border.size())) continue;
    std::vector<int> loop(mesh.polygon_loop(p), mesh.polygon_loop(p) + mesh.polygon_size(p));
    std::sort(loop.begin(), loop.end());
    if (loop == border) return true;
  }
  return false;
}

// Drops polygons with keep_polygon == 0 (from the mesh and their cells) and vertices no loop
// uses, renumbering both compactly. `loops` gives new loops for some polygons (-1 size: none).
void rebuild(VertexMesh &mesh, std::vector<double> &x, const std::vector<std::uint8_t> &keep_polygon,
             const std::vector<std::vector<int>> &loops, const std::vector<int> &sign_override, SurfaceMergeStats *stats)
{
  VertexMesh out;
  std::vector<int> new_polygon(mesh.num_polygons(), -1);
  for (int p = 0; p < mesh.num_polygons(); ++p) {
    if (!keep_polygon[p]) continue;
    new_polygon[p] = out.add_polygon(loops[p].empty() ? std::vector<int>(mesh.polygon_loop(p), mesh.polygon_loop(p) + mesh.polygon_size(p)) : loops[p]);
  }
  for (int c = 0; c < mesh.num_cells(); ++c) {
    std::vector<int> polygons;
    std::vector<std::int8_t> signs;
    for (int i = mesh.cell_offsets[c]; i < mesh.cell_offsets[c + 1]; ++i) {
      const int p = mesh.cell_polygons[i];
      if (!keep_polygon[p]) continue;
      polygons.push_back(new_polygon[p]);
      signs.push_back(sign_override[p] != 0 ? static_cast<std::int8_t>(sign_override[p]) : mesh.cell_signs[i]);
    }
    out.add_cell(polygons, signs);
  }
  std::vector<int> new_vertex(mesh.num_vertices, -1);
  for (int v : out.polygon_vertices) new_vertex[v] = 0;
  std::vector<double> y;
  for (int v = 0; v < mesh.num_vertices; ++v)
    if (new_vertex[v] == 0) {
      new_vertex[v] = out.num_vertices++;
      y.insert(y.end(), x.begin() + 3 * v, x.begin() + 3 * v + 3);
    }
  for (int &v : out.polygon_vertices) v = new_vertex[v];
  stats->removed_vertices += mesh.num_vertices - out.num_vertices;
  out.build_incidence();
  mesh = std::move(out);
  x = std::move(y);
}

// Step 1: one polygon per patch of exterior polygons of a cell.
void merge_patches(VertexMesh &mesh, std::vector<double> &x, SurfaceMergeStats *stats)
{
  const int np = mesh.num_polygons();
  std::vector<int> sign(np, 0), parent(np);
  std::iota(parent.begin(), parent.end(), 0);
  for (int c = 0; c < mesh.num_cells(); ++c)
    for (int i = mesh.cell_offsets[c]; i < mesh.cell_offsets[c + 1]; ++i)
      if (mesh.exterior[mesh.cell_polygons[i]]) sign[mesh.cell_polygons[i]] = mesh.cell_signs[i];
  // Exterior polygons of one cell sharing an edge that only they use are one patch.
  std::vector<std::vector<int>> edge_polygons(mesh.edges.size());
  for (int p = 0; p < np; ++p)
    for (int i = mesh.polygon_offsets[p]; i < mesh.polygon_offsets[p + 1]; ++i) edge_polygons[mesh.polygon_edges[i]].push_back(p);
  for (const auto &polygons : edge_polygons)
    if (polygons.size() == 2 && mesh.exterior[polygons[0]] && mesh.exterior[polygons[1]] &&
        mesh.polygon_cells[polygons[0]][0] == mesh.polygon_cells[polygons[1]][0])
      parent[find_root(parent, polygons[0])] = find_root(parent, polygons[1]);
  std::vector<std::vector<std::pair<int, int>>> patches(np);
  for (int p = 0; p < np; ++p)
    if (mesh.exterior[p]) patches[find_root(parent, p)].emplace_back(p, sign[p]);

  std::vector<std::uint8_t> keep(np, 1);
  std::vector<std::vector<int>> loops(np);
  std::vector<int> sign_override(np, 0);
  for (const auto &patch : patches) {
    if (patch.size() < 2) continue;
    std::vector<int> border = patch_border(mesh, patch);
    if (border.empty() || static_cast<int>(border.size()) > kMaxPolygonVertices || bounds_another_polygon(mesh, patch, border)) {
      ++stats->skipped_patches;
      continue;
    }
    ++stats->patches;
    const int first = patch[0].first;
    loops[first] = std::move(border);
    sign_override[first] = 1;
    for (std::size_t i = 1; i < patch.size(); ++i) keep[patch[i].first] = 0;
    stats->removed_polygons += static_cast<int>(patch.size()) - 1;
  }
  rebuild(mesh, x, keep, loops, sign_override, stats);
}

// Step 3: vertices with two edges are dropped from their loops (where each keeps >= 3 vertices).
void drop_two_edge_vertices(VertexMesh &mesh, std::vector<double> &x, SurfaceMergeStats *stats)
{
  std::vector<int> degree(mesh.num_vertices, 0);
  for (const auto &e : mesh.edges) {
    ++degree[e[0]];
    ++degree[e[1]];
  }
  std::vector<std::uint8_t> drop(mesh.num_vertices, 0);
  for (int v = 0; v < mesh.num_vertices; ++v) drop[v] = degree[v] == 2;
  for (int p = 0; p < mesh.num_polygons(); ++p) {
    const int n = mesh.polygon_size(p), *loop = mesh.polygon_loop(p);
    const int dropped = static_cast<int>(std::count_if(loop, loop + n, [&](int v) { return drop[v] != 0; }));
    if (n - dropped < 3)
      for (int k = 0; k < n; ++k) drop[loop[k]] = 0;
  }
  for (int v = 0; v < mesh.num_vertices; ++v) stats->kept_two_edge_vertices += degree[v] == 2 && !drop[v];
  std::vector<std::vector<int>> loops(mesh.num_polygons());
  for (int p = 0; p < mesh.num_polygons(); ++p)
    for (int k = 0; k < mesh.polygon_size(p); ++k)
      if (const int v = mesh.polygon_loop(p)[k]; !drop[v]) loops[p].push_back(v);
  rebuild(mesh, x, std::vector<std::uint8_t>(mesh.num_polygons(), 1), loops, std::vector<int>(mesh.num_polygons(), 0), stats);
}

} // namespace

SurfaceMergeStats merge_exterior_patches(VertexMesh &mesh, std::vector<double> &x)
{
  SurfaceMergeStats stats;
  merge_patches(mesh, x, &stats);
  drop_two_edge_vertices(mesh, x, &stats);
  if (std::string error = mesh.validate(); !error.empty()) throw std::logic_error("merge_exterior_patches produced an invalid mesh: " + error);
  return stats;
}

} // namespace sf
