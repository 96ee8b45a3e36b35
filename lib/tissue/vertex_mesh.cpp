#include "tissue/vertex_mesh.hpp"

#include <algorithm>
#include <utility>

namespace sf {

namespace {

std::array<int, 2> sorted_pair(int a, int b) { return a < b ? std::array<int, 2>{a, b} : std::array<int, 2>{b, a}; }

std::string polygon_name(int p) { return "polygon " + std::to_string(p); }
std::string cell_name(int c) { return "cell " + std::to_string(c); }

// Loop sizes >= 3, vertices in range and distinct within each loop; no two polygons with the
// same vertex set.
std::string check_polygons(const VertexMesh &m, const std::vector<int> &polygons)
{
  std::vector<std::pair<std::vector<int>, int>> keys(polygons.size());
  for (std::size_t i = 0; i < polygons.size(); ++i) {
    const int p = polygons[i];
    const int n = m.polygon_size(p);
    if (n < 3) return polygon_name(p) + " has " + std::to_string(n) + " vertices (at least 3 required)";
    std::vector<int> key(m.polygon_loop(p), m.polygon_loop(p) + n);
    for (int v : key)
      if (v < 0 || v >= m.num_vertices) return polygon_name(p) + " refers to vertex " + std::to_string(v) + " out of range";
    std::sort(key.begin(), key.end());
    if (std::adjacent_find(key.begin(), key.end()) != key.end()) return polygon_name(p) + " repeats a vertex";
    keys[i] = {std::move(key), p};
  }
  std::sort(keys.begin(), keys.end());
  for (std::size_t i = 1; i < keys.size(); ++i)
    if (keys[i].first == keys[i - 1].first)
      return polygon_name(keys[i - 1].second) + " and " + polygon_name(keys[i].second) + " have the same vertices";
  return {};
}

// The derived arrays are there for the polygons present (what reading them needs).
std::string check_incidence_sizes(const VertexMesh &m)
{
  if (static_cast<int>(m.polygon_cells.size()) != m.num_polygons() || static_cast<int>(m.exterior.size()) != m.num_polygons() ||
      m.polygon_edges.size() != m.polygon_vertices.size())
    return "derived incidence arrays are missing or stale (call build_incidence())";
  if (static_cast<int>(m.polygon_ids.size()) != m.num_polygons()) return "polygon ids do not match the polygons";
  return {};
}

// Each polygon in one or two cells, with opposite signs when in two; the derived arrays agree.
std::string check_polygon_cells(const VertexMesh &m)
{
  if (std::string error = check_incidence_sizes(m); !error.empty()) return error;
  std::vector<int> count(m.num_polygons(), 0), sign_sum(m.num_polygons(), 0);
  std::vector<std::array<int, 2>> cells(m.num_polygons(), {-1, -1});
  for (int c = 0; c < m.num_cells(); ++c)
    for (int i = m.cell_offsets[c]; i < m.cell_offsets[c + 1]; ++i) {
      const int p = m.cell_polygons[i];
      if (p < 0 || p >= m.num_polygons()) return cell_name(c) + " refers to polygon " + std::to_string(p) + " out of range";
      if (m.cell_signs[i] != 1 && m.cell_signs[i] != -1) return cell_name(c) + " has an orientation sign other than +-1";
      if (count[p] < 2) cells[p][count[p]] = c;
      ++count[p];
      sign_sum[p] += m.cell_signs[i];
    }
  for (int p = 0; p < m.num_polygons(); ++p) {
    if (count[p] == 0) return polygon_name(p) + " belongs to no cell";
    if (count[p] > 2) return polygon_name(p) + " belongs to " + std::to_string(count[p]) + " cells";
    if (count[p] == 2 && cells[p][0] == cells[p][1]) return polygon_name(p) + " appears twice in " + cell_name(cells[p][0]);
    if (count[p] == 2 && sign_sum[p] != 0)
      return polygon_name(p) + " has the same orientation in " + cell_name(cells[p][0]) + " and " + cell_name(cells[p][1]);
    if (cells[p] != m.polygon_cells[p] || m.exterior[p] != (count[p] == 1))
      return polygon_name(p) + ": stale polygon_cells/exterior (call build_incidence())";
  }
  return {};
}

// Edge list sorted without repeats, and every side of `polygons` is the edge recorded for it.
std::string check_edges(const VertexMesh &m, const std::vector<int> &polygons)
{
  // Element by element: std::array's comparisons call memcmp, which dominated this check.
  for (std::size_t e = 0; e < m.edges.size(); ++e) {
    const auto [a, b] = m.edges[e];
    if (a >= b) return "edge " + std::to_string(e) + " is not stored as (a < b)";
    if (e > 0 && !(m.edges[e - 1][0] < a || (m.edges[e - 1][0] == a && m.edges[e - 1][1] < b)))
      return "edge list is unsorted or has a duplicate at " + std::to_string(e);
  }
  for (int p : polygons) {
    const int n = m.polygon_size(p), *loop = m.polygon_loop(p);
    for (int k = 0; k < n; ++k) {
      const int e = m.polygon_edges[m.polygon_offsets[p] + k];
      const auto side = sorted_pair(loop[k], loop[k + 1 < n ? k + 1 : 0]);
      if (e < 0 || e >= static_cast<int>(m.edges.size()) || m.edges[e][0] != side[0] || m.edges[e][1] != side[1])
        return polygon_name(p) + ": side " + std::to_string(k) + " does not match its recorded edge";
    }
  }
  return {};
}

// Every cell a closed oriented surface of sphere topology: each of its edges traversed once in
// each direction by its (sign-oriented) loops, and V - E + F = 2.
std::string check_cell_surfaces(const VertexMesh &m, const std::vector<int> &cells)
{
  std::vector<std::array<int, 2>> directed;
  std::vector<int> vertices;
  for (int c : cells) {
    directed.clear();
    vertices.clear();
    for (int i = m.cell_offsets[c]; i < m.cell_offsets[c + 1]; ++i) {
      const int p = m.cell_polygons[i], n = m.polygon_size(p), *loop = m.polygon_loop(p);
      for (int k = 0; k < n; ++k) {
        const int a = loop[k], b = loop[(k + 1) % n];
        directed.push_back(m.cell_signs[i] > 0 ? std::array<int, 2>{a, b} : std::array<int, 2>{b, a});
        vertices.push_back(a);
      }
    }
    std::sort(directed.begin(), directed.end());
    if (auto d = std::adjacent_find(directed.begin(), directed.end()); d != directed.end())
      return cell_name(c) + ": edge (" + std::to_string((*d)[0]) + ", " + std::to_string((*d)[1]) +
             ") is traversed twice in the same direction (inconsistent orientation)";
    for (const auto &d : directed)
      if (!std::binary_search(directed.begin(), directed.end(), std::array<int, 2>{d[1], d[0]}))
        return cell_name(c) + ": edge (" + std::to_string(d[0]) + ", " + std::to_string(d[1]) +
               ") is used by only one of its polygons (open surface)";
    std::sort(vertices.begin(), vertices.end());
    const long nv = std::unique(vertices.begin(), vertices.end()) - vertices.begin();
    const long ne = static_cast<long>(directed.size()) / 2, nf = m.cell_size(c);
    if (nv - ne + nf != 2)
      return cell_name(c) + ": V - E + F = " + std::to_string(nv) + " - " + std::to_string(ne) + " + " + std::to_string(nf) +
             " != 2";
  }
  return {};
}

// No two cells share more than one polygon (among the interior polygons listed).
std::string check_cell_pairs(const VertexMesh &m, const std::vector<int> &polygons)
{
  std::vector<std::array<int, 2>> pairs;
  for (int p : polygons)
    if (!m.exterior[p]) pairs.push_back(sorted_pair(m.polygon_cells[p][0], m.polygon_cells[p][1]));
  std::sort(pairs.begin(), pairs.end());
  if (auto d = std::adjacent_find(pairs.begin(), pairs.end()); d != pairs.end())
    return cell_name((*d)[0]) + " and " + cell_name((*d)[1]) + " share more than one polygon";
  return {};
}

} // namespace

std::vector<int> VertexMesh::cell_vertices(int c) const
{
  std::vector<int> vertices;
  for (int i = cell_offsets[c]; i < cell_offsets[c + 1]; ++i) {
    const int p = cell_polygons[i];
    for (int k = 0; k < polygon_size(p); ++k) {
      const int v = polygon_loop(p)[k];
      if (std::find(vertices.begin(), vertices.end(), v) == vertices.end()) vertices.push_back(v);
    }
  }
  return vertices;
}

int VertexMesh::add_polygon(const std::vector<int> &loop)
{
  // Sides whose edge is not known yet, if the sides' edges are kept (refresh_incidence).
  if (polygon_edges.size() == polygon_vertices.size()) polygon_edges.insert(polygon_edges.end(), loop.size(), -1);
  polygon_vertices.insert(polygon_vertices.end(), loop.begin(), loop.end());
  polygon_offsets.push_back(static_cast<int>(polygon_vertices.size()));
  polygon_ids.push_back(next_polygon_id++);
  return num_polygons() - 1;
}

int VertexMesh::add_cell(const std::vector<int> &polygons, const std::vector<std::int8_t> &signs)
{
  cell_polygons.insert(cell_polygons.end(), polygons.begin(), polygons.end());
  cell_signs.insert(cell_signs.end(), signs.begin(), signs.end());
  cell_offsets.push_back(static_cast<int>(cell_polygons.size()));
  return num_cells() - 1;
}

void VertexMesh::build_polygon_cells()
{
  const int np = num_polygons();
  polygon_cells.assign(np, {-1, -1});
  std::vector<int> count(np, 0);
  for (int c = 0; c < num_cells(); ++c)
    for (int i = cell_offsets[c]; i < cell_offsets[c + 1]; ++i) {
      const int p = cell_polygons[i];
      if (p >= 0 && p < np && count[p] < 2) polygon_cells[p][count[p]] = c;
      if (p >= 0 && p < np) ++count[p];
    }
  exterior.assign(np, 0);
  for (int p = 0; p < np; ++p) exterior[p] = count[p] == 1;
}

void VertexMesh::build_incidence()
{
  build_polygon_cells();
  const int np = num_polygons();

  // Edges sorted by (a, b) without a global sort: bucket each side under its smaller end, then
  // sort the (few) entries of each bucket. A side with a vertex out of range gets no edge (-1).
  std::vector<std::array<int, 2>> side(polygon_vertices.size());
  std::vector<int> start(num_vertices + 1, 0);
  for (int p = 0; p < np; ++p) {
    const int begin = polygon_offsets[p], end = polygon_offsets[p + 1];
    for (int i = begin; i < end; ++i) {
      side[i] = sorted_pair(polygon_vertices[i], polygon_vertices[i + 1 < end ? i + 1 : begin]);
      if (side[i][0] >= 0 && side[i][1] < num_vertices) ++start[side[i][0] + 1];
      else side[i] = {-1, -1};
    }
  }
  for (int v = 0; v < num_vertices; ++v) start[v + 1] += start[v];
  // Each bucket entry is (the side's larger end, the side): sorted by end, a run of equal ends
  // is one edge, numbered as it is reached, which every side in the run records.
  std::vector<std::array<int, 2>> bucket(start.back());
  std::vector<int> fill(start.begin(), start.end() - 1);
  for (std::size_t i = 0; i < side.size(); ++i)
    if (side[i][0] >= 0) bucket[fill[side[i][0]]++] = {side[i][1], static_cast<int>(i)};
  polygon_edges.assign(side.size(), -1);
  edges.clear();
  for (int a = 0; a < num_vertices; ++a) {
    const auto begin = bucket.begin() + start[a], end = bucket.begin() + start[a + 1];
    std::sort(begin, end, [](const auto &u, const auto &v) { return u[0] < v[0] || (u[0] == v[0] && u[1] < v[1]); });
    for (auto it = begin; it != end; ++it) {
      if (it == begin || (*it)[0] != it[-1][0]) edges.push_back({a, (*it)[0]});
      polygon_edges[(*it)[1]] = static_cast<int>(edges.size()) - 1;
    }
  }
}

void VertexMesh::refresh_incidence(const std::vector<int> &touched)
{
  if (polygon_edges.size() != polygon_vertices.size()) { // the sides' edges were not carried along
    build_incidence();
    return;
  }
  build_polygon_cells();
  const int nv = num_vertices, np = num_polygons();
  std::vector<std::uint8_t> mark(nv, 0);
  for (int v : touched)
    if (v >= 0 && v < nv) mark[v] = 1;
  // Plain pointers: the side-edge stores cannot alias the loops, so they are not re-read.
  const int *__restrict offsets = polygon_offsets.data(), *__restrict loops = polygon_vertices.data();
  int *__restrict side_edge = polygon_edges.data();
  const std::uint8_t *__restrict marked = mark.data();
  // An edge between untouched vertices is unchanged (its ends' edge sets are) and keeps its
  // sides; the edges at a touched vertex are read from the sides, whose edges are then looked up.
  std::vector<std::array<int, 2>> fresh;
  std::vector<std::pair<int, std::array<int, 2>>> lookup; // side, its edge
  for (int p = 0; p < np; ++p) {
    const int begin = offsets[p], end = offsets[p + 1];
    for (int i = begin; i < end; ++i) {
      const int u = loops[i], v = loops[i + 1 < end ? i + 1 : begin];
      if (u < 0 || v < 0 || u >= nv || v >= nv) side_edge[i] = -1;
      else if (marked[u] | marked[v]) {
        fresh.push_back(sorted_pair(u, v));
        lookup.emplace_back(i, fresh.back());
      } else if (side_edge[i] < 0) {
        lookup.emplace_back(i, sorted_pair(u, v));
      }
    }
  }
  auto less = [](const std::array<int, 2> &e, const std::array<int, 2> &f) { return e[0] < f[0] || (e[0] == f[0] && e[1] < f[1]); };
  std::sort(fresh.begin(), fresh.end(), less);
  fresh.erase(std::unique(fresh.begin(), fresh.end()), fresh.end());
  // Merged in order into a kept scratch list (no allocation per reconnection); an old edge kept
  // gets its new number in `renumbered`.
  static thread_local std::vector<std::array<int, 2>> merged;
  merged.clear();
  std::vector<int> renumbered(edges.size(), -1);
  auto next_fresh = fresh.begin();
  for (std::size_t e = 0; e < edges.size(); ++e) {
    const auto [a, b] = edges[e];
    if (b >= nv || marked[a] || marked[b]) continue;
    for (; next_fresh != fresh.end() && less(*next_fresh, edges[e]); ++next_fresh) merged.push_back(*next_fresh);
    renumbered[e] = static_cast<int>(merged.size());
    merged.push_back(edges[e]);
  }
  merged.insert(merged.end(), next_fresh, fresh.end());
  edges.swap(merged);

  const int *__restrict renumber = renumbered.data();
  const std::size_t ns = polygon_edges.size();
  for (std::size_t i = 0; i < ns; ++i) side_edge[i] = side_edge[i] >= 0 ? renumber[side_edge[i]] : -1;
  for (const auto &[i, side] : lookup) {
    const auto found = std::lower_bound(edges.begin(), edges.end(), side, less);
    if (found == edges.end() || *found != side) { // `touched` missed a changed vertex: rebuild instead
      build_incidence();
      return;
    }
    side_edge[i] = static_cast<int>(found - edges.begin());
  }
}

std::string VertexMesh::validate() const
{
  std::vector<int> all_cells(num_cells()), all_polygons(num_polygons());
  for (int c = 0; c < num_cells(); ++c) all_cells[c] = c;
  for (int p = 0; p < num_polygons(); ++p) all_polygons[p] = p;
  return validate_subset(all_cells, all_polygons);
}

std::string VertexMesh::validate_near(const std::vector<int> &vertices) const
{
  // Sizes only: validate_subset checks the incidence in full.
  if (std::string error = check_incidence_sizes(*this); !error.empty()) return error;
  std::vector<std::uint8_t> marked(num_vertices, 0);
  for (int v : vertices)
    if (v >= 0 && v < num_vertices) marked[v] = 1;
  std::vector<int> cells;
  for (int p = 0; p < num_polygons(); ++p) {
    const int *loop = polygon_loop(p);
    if (std::none_of(loop, loop + polygon_size(p), [&](int v) { return v >= 0 && v < num_vertices && marked[v]; })) continue;
    for (int c : polygon_cells[p])
      if (c >= 0) cells.push_back(c);
  }
  std::sort(cells.begin(), cells.end());
  cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
  std::vector<int> polygons;
  for (int c : cells) polygons.insert(polygons.end(), cell_polygons.begin() + cell_offsets[c], cell_polygons.begin() + cell_offsets[c + 1]);
  std::sort(polygons.begin(), polygons.end());
  polygons.erase(std::unique(polygons.begin(), polygons.end()), polygons.end());
  return validate_subset(cells, polygons);
}

std::string VertexMesh::validate_subset(const std::vector<int> &cells, const std::vector<int> &polygons) const
{
  if (cell_signs.size() != cell_polygons.size()) return "cell_signs and cell_polygons differ in length";
  for (int p : polygons)
    if (p < 0 || p >= num_polygons()) return "a cell refers to polygon " + std::to_string(p) + " out of range";
  if (std::string error = check_polygons(*this, polygons); !error.empty()) return error;
  if (std::string error = check_polygon_cells(*this); !error.empty()) return error;
  if (std::string error = check_edges(*this, polygons); !error.empty()) return error;
  if (std::string error = check_cell_surfaces(*this, cells); !error.empty()) return error;
  return check_cell_pairs(*this, polygons);
}

} // namespace sf
