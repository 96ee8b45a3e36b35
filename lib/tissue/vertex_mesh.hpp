#pragma once
// Topology of a 3D vertex model: vertices, edges, polygons (ordered vertex loops) and cells
// (polygons with an orientation sign), in flat CSR-like index arrays. Positions live outside,
// in a node-indexed array x[3 * node]. Conventions are in docs/design/tissue.md.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace sf {

struct VertexMesh {
  int num_vertices = 0;

  // Polygon p is the loop polygon_vertices[polygon_offsets[p] .. polygon_offsets[p + 1]).
  std::vector<int> polygon_offsets{0};
  std::vector<int> polygon_vertices;

  // Cell c has the polygons cell_polygons[cell_offsets[c] .. cell_offsets[c + 1]); sign +1 when
  // the loop's right-hand normal points out of the cell, -1 when it points in.
  std::vector<int> cell_offsets{0};
  std::vector<int> cell_polygons;
  std::vector<std::int8_t> cell_signs;

  // A stable identity per polygon (kept through the index renaming of removals), so that
  // what refers to a polygon (a linker) can tell whether a reconnection eliminated it.
  std::vector<std::int64_t> polygon_ids;
  std::int64_t next_polygon_id = 0;

  // Derived by build_incidence(): for each polygon its cell(s), {first, second or -1} in the
  // order the cells list it; exterior = polygon of a single cell; the sorted edge list (a < b)
  // and, parallel to polygon_vertices, the edge from loop vertex k to vertex k + 1.
  std::vector<std::array<int, 2>> polygon_cells;
  std::vector<std::uint8_t> exterior;
  std::vector<std::array<int, 2>> edges;
  std::vector<int> polygon_edges;

  int num_polygons() const { return static_cast<int>(polygon_offsets.size()) - 1; }
  int num_cells() const { return static_cast<int>(cell_offsets.size()) - 1; }
  int polygon_size(int p) const { return polygon_offsets[p + 1] - polygon_offsets[p]; }
  const int *polygon_loop(int p) const { return polygon_vertices.data() + polygon_offsets[p]; }
  int cell_size(int c) const { return cell_offsets[c + 1] - cell_offsets[c]; }
  // The distinct vertices of cell c, in the order its polygons first reach them.
  std::vector<int> cell_vertices(int c) const;

  int add_polygon(const std::vector<int> &loop);
  int add_cell(const std::vector<int> &polygons, const std::vector<std::int8_t> &signs);
  // Recomputes the derived arrays from polygons and cells.
  void build_incidence();
  // The same result after an edit, cheaper: when the derived arrays were current before it,
  // `touched` lists every vertex whose set of edges the edit changed (a superset will do;
  // vertices removed from the end need not be listed) and polygon_edges was carried along with
  // polygon_vertices (each side between untouched vertices keeps its old edge number; the loop
  // edits of reconnection_edit.hpp and add_polygon do this). The edges between untouched
  // vertices are kept and renumbered instead of re-sorted.
  void refresh_incidence(const std::vector<int> &touched);
  // Empty when the mesh is a valid set of closed, consistently oriented cells (see the .cpp);
  // otherwise a description of the first problem found.
  std::string validate() const;
  // The same checks for what an edit at `vertices` can break: the cells with a polygon through
  // one of them (surfaces, V - E + F, shared polygons, duplicate polygons among theirs, their
  // polygons' sides against the edge list), plus the whole-mesh checks of the cell incidence and
  // of the edge list's order. A reconnection touches only such cells.
  std::string validate_near(const std::vector<int> &vertices) const;

private:
  void build_polygon_cells();
  std::string validate_subset(const std::vector<int> &cells, const std::vector<int> &polygons) const;
};

} // namespace sf
