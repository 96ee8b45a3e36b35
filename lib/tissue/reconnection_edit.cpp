#include "tissue/reconnection_edit.hpp"

#include <algorithm>

namespace sf {

namespace {

// Rebuilds CSR rows: row r becomes rows[r] where given, else stays. Returns the new offsets.
template <class T>
std::vector<int> rewrite_rows(const std::vector<int> &offsets, std::vector<T> &values, const std::vector<std::pair<int, std::vector<T>>> &rows)
{
  const int n = static_cast<int>(offsets.size()) - 1;
  std::vector<const std::vector<T> *> replacement(n, nullptr);
  for (const auto &[r, row] : rows) replacement[r] = &row;
  std::vector<T> out;
  out.reserve(values.size() + 8);
  std::vector<int> new_offsets{0};
  new_offsets.reserve(offsets.size());
  for (int r = 0; r < n; ++r) {
    if (replacement[r]) out.insert(out.end(), replacement[r]->begin(), replacement[r]->end());
    else out.insert(out.end(), values.begin() + offsets[r], values.begin() + offsets[r + 1]);
    new_offsets.push_back(static_cast<int>(out.size()));
  }
  values = std::move(out);
  return new_offsets;
}

// Rewrites the listed cells (polygons and parallel signs).
void replace_cells(VertexMesh &mesh, const std::vector<std::pair<int, std::vector<int>>> &polygons,
                   const std::vector<std::pair<int, std::vector<std::int8_t>>> &signs)
{
  std::vector<int> offsets = rewrite_rows(mesh.cell_offsets, mesh.cell_polygons, polygons);
  rewrite_rows(mesh.cell_offsets, mesh.cell_signs, signs);
  mesh.cell_offsets = std::move(offsets);
}

} // namespace

void replace_loops(VertexMesh &mesh, const std::vector<std::pair<int, std::vector<int>>> &loops)
{
  // The sides' edges travel with their loops (VertexMesh::refresh_incidence); a new loop's are unknown.
  if (mesh.polygon_edges.size() == mesh.polygon_vertices.size()) {
    std::vector<std::pair<int, std::vector<int>>> unknown;
    for (const auto &[p, loop] : loops) unknown.emplace_back(p, std::vector<int>(loop.size(), -1));
    rewrite_rows(mesh.polygon_offsets, mesh.polygon_edges, unknown);
  }
  mesh.polygon_offsets = rewrite_rows(mesh.polygon_offsets, mesh.polygon_vertices, loops);
}

void add_polygon_to_cell(VertexMesh &mesh, int cell, int polygon, std::int8_t sign)
{
  const auto first = mesh.cell_offsets[cell], last = mesh.cell_offsets[cell + 1];
  std::vector<int> polygons(mesh.cell_polygons.begin() + first, mesh.cell_polygons.begin() + last);
  std::vector<std::int8_t> signs(mesh.cell_signs.begin() + first, mesh.cell_signs.begin() + last);
  polygons.push_back(polygon);
  signs.push_back(sign);
  replace_cells(mesh, {{cell, std::move(polygons)}}, {{cell, std::move(signs)}});
}

void remove_polygon(VertexMesh &mesh, int polygon)
{
  std::vector<std::pair<int, std::vector<int>>> polygons;
  std::vector<std::pair<int, std::vector<std::int8_t>>> signs;
  for (int c = 0; c < mesh.num_cells(); ++c) {
    const auto first = mesh.cell_polygons.begin() + mesh.cell_offsets[c], last = mesh.cell_polygons.begin() + mesh.cell_offsets[c + 1];
    if (std::find(first, last, polygon) == last) continue;
    std::vector<int> kept;
    std::vector<std::int8_t> kept_signs;
    for (int i = mesh.cell_offsets[c]; i < mesh.cell_offsets[c + 1]; ++i)
      if (mesh.cell_polygons[i] != polygon) {
        kept.push_back(mesh.cell_polygons[i]);
        kept_signs.push_back(mesh.cell_signs[i]);
      }
    polygons.emplace_back(c, std::move(kept));
    signs.emplace_back(c, std::move(kept_signs));
  }
  replace_cells(mesh, polygons, signs);

  const int moved = mesh.num_polygons() - 1;
  if (polygon != moved) {
    replace_loops(mesh, {{polygon, std::vector<int>(mesh.polygon_loop(moved), mesh.polygon_loop(moved) + mesh.polygon_size(moved))}});
    std::replace(mesh.cell_polygons.begin(), mesh.cell_polygons.end(), moved, polygon);
    mesh.polygon_ids[polygon] = mesh.polygon_ids[moved];
  }
  mesh.polygon_ids.pop_back();
  if (mesh.polygon_edges.size() == mesh.polygon_vertices.size()) mesh.polygon_edges.resize(mesh.polygon_offsets[moved]);
  mesh.polygon_vertices.resize(mesh.polygon_offsets[moved]);
  mesh.polygon_offsets.pop_back();
}

int remove_vertex(VertexMesh &mesh, std::vector<double> &positions, int vertex)
{
  const int moved = mesh.num_vertices - 1;
  if (vertex != moved) {
    std::replace(mesh.polygon_vertices.begin(), mesh.polygon_vertices.end(), moved, vertex);
    std::copy_n(positions.begin() + 3 * moved, 3, positions.begin() + 3 * vertex);
  }
  positions.resize(3 * moved);
  mesh.num_vertices = moved;
  return moved;
}

} // namespace sf
