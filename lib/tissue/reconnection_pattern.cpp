#include "tissue/reconnection_pattern.hpp"

#include <algorithm>

namespace sf {

namespace {

constexpr int kNotThere = -2; // "the polygon is not beside this cell" (-1 is the outside)

// Cells of polygon p with the outside as -1.
std::array<int, 2> cells_of(const VertexMesh &mesh, int p) { return mesh.polygon_cells[p]; }

// The cell on the other side of p from `cell` (which may be -1), or kNotThere.
int across(const VertexMesh &mesh, int p, int cell)
{
  const auto c = cells_of(mesh, p);
  if (c[0] == cell) return c[1];
  if (c[1] == cell) return c[0];
  return kNotThere;
}

// The single cell (or outside) beside both p and q, or kNotThere.
int common_cell(const VertexMesh &mesh, int p, int q)
{
  const auto cp = cells_of(mesh, p), cq = cells_of(mesh, q);
  int found = kNotThere, count = 0;
  for (int c : cp)
    if (c == cq[0] || c == cq[1]) {
      found = c;
      ++count;
    }
  return count == 1 ? found : kNotThere;
}

// Pair index m of {i, j} = {m, m + 1 mod 3}.
int pair_index(int i, int j) { return (i + 1) % 3 == j ? i : j; }

bool distinct(const std::array<int, 3> &v) { return v[0] != v[1] && v[1] != v[2] && v[0] != v[2]; }
bool disjoint(const std::array<int, 3> &u, const std::array<int, 3> &v)
{
  for (int x : u)
    if (index_of(v, x) >= 0) return false;
  return true;
}

// The caps Q[m] of vertex v: its polygons other than `around`, each through v's neighbours
// next[m] and next[m + 1]. Returns a reason on failure.
std::string find_caps(const VertexMesh &mesh, const VertexPolygons &vp, int v, const std::array<int, 3> &around,
                      const std::array<int, 3> &next, std::array<int, 3> *caps)
{
  caps->fill(-1);
  for (int i = 0; i < vp.count(v); ++i) {
    const int p = vp.of(v)[i];
    if (index_of(around, p) >= 0) continue;
    const auto nb = loop_neighbours(mesh, p, v);
    const int u = index_of(next, nb[0]), w = index_of(next, nb[1]);
    if (u < 0 || w < 0) return "a polygon at an end vertex leaves the pattern";
    int &slot = (*caps)[pair_index(u, w)];
    if (slot >= 0) return "two polygons at an end vertex through the same neighbours";
    slot = p;
  }
  return {};
}

// The cell all three caps share with their around-cells (A or B), or kNotThere.
int end_cell(const VertexMesh &mesh, const std::array<int, 3> &caps, const std::array<int, 3> &around_cells)
{
  const int cell = across(mesh, caps[0], around_cells[0]);
  for (int m = 1; m < 3; ++m)
    if (across(mesh, caps[m], around_cells[m]) != cell) return kNotThere;
  return cell;
}

bool share_polygon(const VertexMesh &mesh, int c, int d)
{
  for (int i = mesh.cell_offsets[c]; i < mesh.cell_offsets[c + 1]; ++i)
    if (across(mesh, mesh.cell_polygons[i], c) == d) return true;
  return false;
}

} // namespace

VertexPolygons vertex_polygons(const VertexMesh &mesh)
{
  VertexPolygons vp;
  vp.offsets.assign(mesh.num_vertices + 1, 0);
  for (int v : mesh.polygon_vertices) ++vp.offsets[v + 1];
  for (int v = 0; v < mesh.num_vertices; ++v) vp.offsets[v + 1] += vp.offsets[v];
  vp.polygons.resize(mesh.polygon_vertices.size());
  std::vector<int> fill(vp.offsets.begin(), vp.offsets.end() - 1);
  for (int p = 0; p < mesh.num_polygons(); ++p)
    for (int k = 0; k < mesh.polygon_size(p); ++k) vp.polygons[fill[mesh.polygon_loop(p)[k]]++] = p;
  return vp;
}

int loop_index(const VertexMesh &mesh, int p, int v)
{
  const int n = mesh.polygon_size(p), *loop = mesh.polygon_loop(p);
  for (int k = 0; k < n; ++k)
    if (loop[k] == v) return k;
  return -1;
}

std::array<int, 2> loop_neighbours(const VertexMesh &mesh, int p, int v)
{
  const int n = mesh.polygon_size(p), *loop = mesh.polygon_loop(p), k = loop_index(mesh, p, v);
  return {loop[(k + n - 1) % n], loop[(k + 1) % n]};
}

bool loop_has_edge(const VertexMesh &mesh, int p, int u, int v)
{
  if (loop_index(mesh, p, u) < 0) return false;
  const auto nb = loop_neighbours(mesh, p, u);
  return nb[0] == v || nb[1] == v;
}

int index_of(const std::array<int, 3> &values, int v)
{
  const auto it = std::find(values.begin(), values.end(), v);
  return it == values.end() ? -1 : static_cast<int>(it - values.begin());
}

std::string find_edge_pattern(const VertexMesh &mesh, const VertexPolygons &vp, int a, int b, EdgePattern *pat)
{
  // A generic vertex has 4 edges and 6 polygons; inside or on the surface (three cells and the outside).
  if (vp.count(a) != 6 || vp.count(b) != 6) return "I->H: an end vertex is not in exactly 6 polygons";
  pat->a = a;
  pat->b = b;
  int n = 0;
  for (int i = 0; i < vp.count(a); ++i) {
    const int p = vp.of(a)[i];
    if (!loop_has_edge(mesh, p, a, b)) continue;
    if (n == 3) return "I->H: edge in more than 3 polygons";
    pat->around[n++] = p;
  }
  if (n != 3) return "I->H: edge not in 3 polygons";
  for (int k = 0; k < 3; ++k) {
    const int p = pat->around[k];
    if (mesh.polygon_size(p) < 4) return "I->H: a polygon around the edge is a triangle";
    const auto na = loop_neighbours(mesh, p, a), nb = loop_neighbours(mesh, p, b);
    pat->a_next[k] = na[0] == b ? na[1] : na[0];
    pat->b_next[k] = nb[0] == a ? nb[1] : nb[0];
  }
  if (!distinct(pat->a_next) || !distinct(pat->b_next) || !disjoint(pat->a_next, pat->b_next))
    return "I->H: end-vertex neighbours repeat";
  if (auto r = find_caps(mesh, vp, a, pat->around, pat->a_next, &pat->a_caps); !r.empty()) return "I->H: " + r;
  if (auto r = find_caps(mesh, vp, b, pat->around, pat->b_next, &pat->b_caps); !r.empty()) return "I->H: " + r;
  for (int m = 0; m < 3; ++m) {
    pat->around_cells[m] = common_cell(mesh, pat->around[m], pat->around[(m + 1) % 3]);
    if (pat->around_cells[m] == kNotThere) return "I->H: polygons around the edge do not bound one cell each";
  }
  if (!distinct(pat->around_cells)) return "I->H: a cell (or the outside) twice around the edge";
  pat->cell_a = end_cell(mesh, pat->a_caps, pat->around_cells);
  pat->cell_b = end_cell(mesh, pat->b_caps, pat->around_cells);
  if (pat->cell_a == kNotThere || pat->cell_b == kNotThere) return "I->H: end polygons do not close one cell";
  if (pat->cell_a == pat->cell_b) return pat->cell_a < 0 ? "I->H: both ends outside (would open a hole)" : "I->H: same cell at both ends";
  if (index_of(pat->around_cells, pat->cell_a) >= 0 || index_of(pat->around_cells, pat->cell_b) >= 0)
    return "I->H: an end cell also lies around the edge";
  if (pat->cell_a >= 0 && pat->cell_b >= 0 && share_polygon(mesh, pat->cell_a, pat->cell_b))
    return "I->H: end cells already share a polygon";
  return {};
}

std::string find_triangle_pattern(const VertexMesh &mesh, const VertexPolygons &vp, int triangle, TrianglePattern *pat)
{
  if (mesh.polygon_size(triangle) != 3) return "H->I: not a triangle";
  pat->triangle = triangle;
  std::copy_n(mesh.polygon_loop(triangle), 3, pat->t.begin());
  pat->cell_x = cells_of(mesh, triangle)[0];
  pat->cell_y = cells_of(mesh, triangle)[1];
  for (int v : pat->t)
    if (vp.count(v) != 6) return "H->I: a triangle vertex is not in exactly 6 polygons";
  for (int m = 0; m < 3; ++m) {
    const int u = pat->t[m], w = pat->t[(m + 1) % 3];
    int n = 0;
    std::array<int, 2> beside{};
    for (int i = 0; i < vp.count(u); ++i) {
      const int p = vp.of(u)[i];
      if (p == triangle || !loop_has_edge(mesh, p, u, w)) continue;
      if (n == 2) return "H->I: triangle edge in more than 3 polygons";
      beside[n++] = p;
    }
    if (n != 2) return "H->I: triangle edge not in 3 polygons";
    const bool first_in_x = across(mesh, beside[0], pat->cell_x) != kNotThere;
    if (first_in_x == (across(mesh, beside[1], pat->cell_x) != kNotThere)) return "H->I: cell X not on exactly one side polygon";
    pat->x_caps[m] = beside[first_in_x ? 0 : 1];
    pat->y_caps[m] = beside[first_in_x ? 1 : 0];
    if (mesh.polygon_size(pat->x_caps[m]) < 4 || mesh.polygon_size(pat->y_caps[m]) < 4)
      return "H->I: a polygon beside the triangle is a triangle";
    pat->around_cells[m] = across(mesh, pat->x_caps[m], pat->cell_x);
    if (across(mesh, pat->y_caps[m], pat->cell_y) != pat->around_cells[m]) return "H->I: polygons beside a triangle edge do not share a cell";
  }
  for (int k = 0; k < 3; ++k) {
    const int v = pat->t[k], next = pat->t[(k + 1) % 3], prev = pat->t[(k + 2) % 3];
    pat->sides[k] = -1;
    for (int i = 0; i < vp.count(v); ++i) {
      const int p = vp.of(v)[i];
      if (loop_index(mesh, p, next) >= 0 || loop_index(mesh, p, prev) >= 0) continue;
      if (pat->sides[k] >= 0) return "H->I: two polygons through a triangle vertex only";
      pat->sides[k] = p;
    }
    if (pat->sides[k] < 0) return "H->I: no polygon through a triangle vertex only";
    const auto nx = loop_neighbours(mesh, pat->x_caps[k], v), ny = loop_neighbours(mesh, pat->y_caps[k], v);
    pat->x_next[k] = nx[0] == next ? nx[1] : nx[0];
    pat->y_next[k] = ny[0] == next ? ny[1] : ny[0];
    const auto ns = loop_neighbours(mesh, pat->sides[k], v);
    if (!((ns[0] == pat->x_next[k] && ns[1] == pat->y_next[k]) || (ns[1] == pat->x_next[k] && ns[0] == pat->y_next[k])))
      return "H->I: side polygon does not join the two caps";
  }
  if (!distinct(pat->x_next) || !distinct(pat->y_next) || !disjoint(pat->x_next, pat->y_next))
    return "H->I: triangle-vertex neighbours repeat";
  if (!distinct(pat->around_cells)) return "H->I: a cell (or the outside) twice around the triangle";
  if (index_of(pat->around_cells, pat->cell_x) >= 0 || index_of(pat->around_cells, pat->cell_y) >= 0)
    return "H->I: a triangle cell also lies around it";
  return {};
}

} // namespace sf
