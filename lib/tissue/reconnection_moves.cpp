#include "tissue/reconnection_moves.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "tissue/reconnection_edit.hpp"

namespace sf {

namespace {

std::vector<int> loop_copy(const VertexMesh &mesh, int p) { return {mesh.polygon_loop(p), mesh.polygon_loop(p) + mesh.polygon_size(p)}; }

// v replaced by two vertices: `after_prev` next to v's predecessor, then `before_next`.
std::vector<int> split_vertex(std::vector<int> loop, int v, int after_prev, int before_next)
{
  for (std::size_t k = 0; k < loop.size(); ++k)
    if (loop[k] == v) {
      loop[k] = after_prev;
      loop.insert(loop.begin() + static_cast<long>(k) + 1, before_next);
      break;
    }
  return loop;
}

// The adjacent pair {u, v} (either order, cyclically) replaced by w.
std::vector<int> merge_edge(const std::vector<int> &loop, int u, int v, int w)
{
  const std::size_t n = loop.size();
  std::vector<int> out;
  for (std::size_t k = 0; k < n; ++k) {
    const int here = loop[k], next = loop[(k + 1) % n];
    if ((here == u && next == v) || (here == v && next == u)) {
      if (k + 1 == n) out.erase(out.begin()); // the pair wraps around: its second element led the loop
      out.push_back(w);
      if (k + 1 < n) ++k;
    } else {
      out.push_back(here);
    }
  }
  return out;
}

int sign_in_cell(const VertexMesh &mesh, int cell, int p)
{
  for (int i = mesh.cell_offsets[cell]; i < mesh.cell_offsets[cell + 1]; ++i)
    if (mesh.cell_polygons[i] == p) return mesh.cell_signs[i];
  return 0;
}

void store(std::vector<double> &x, int v, Vec3 r)
{
  x[3 * v] = r.x;
  x[3 * v + 1] = r.y;
  x[3 * v + 2] = r.z;
}

// Every vertex of the listed polygons' loops, before and after their rewrite: a superset of
// the vertices whose edges the rewrite changes (VertexMesh::refresh_incidence).
std::vector<int> loop_vertices(const VertexMesh &mesh, const std::vector<std::pair<int, std::vector<int>>> &loops)
{
  std::vector<int> out;
  for (const auto &[p, loop] : loops) {
    out.insert(out.end(), mesh.polygon_loop(p), mesh.polygon_loop(p) + mesh.polygon_size(p));
    out.insert(out.end(), loop.begin(), loop.end());
  }
  return out;
}

// Unit vector perpendicular to n.
Vec3 perpendicular(Vec3 n)
{
  const Vec3 trial = std::abs(n.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  const Vec3 e = cross(n, trial);
  return (1.0 / norm(e)) * e;
}

} // namespace

int apply_i_to_h(const Box &box, const EdgePattern &pat, double new_length, VertexMesh &mesh, std::vector<double> &x, std::string *reason)
{
  // Orientation from a real end cell S: each cap of S, read in S's outward orientation, runs
  // a_i -> s -> a_j and becomes a_i -> t_i -> t_j -> a_j, so the triangle (outward of S) runs t_j -> t_i.
  const bool from_a = pat.cell_a >= 0;
  const int side_cell = from_a ? pat.cell_a : pat.cell_b, s = from_a ? pat.a : pat.b;
  const auto &caps = from_a ? pat.a_caps : pat.b_caps;
  const auto &next = from_a ? pat.a_next : pat.b_next;
  std::array<int, 3> succ{-1, -1, -1};
  for (int m = 0; m < 3; ++m) {
    auto nb = loop_neighbours(mesh, caps[m], s);
    if (sign_in_cell(mesh, side_cell, caps[m]) < 0) std::swap(nb[0], nb[1]);
    succ[index_of(next, nb[1])] = index_of(next, nb[0]);
  }
  if (succ[0] < 0 || succ[1] < 0 || succ[2] < 0 || succ[succ[succ[0]]] != 0 || succ[0] == 0) {
    *reason = "I->H: end-cell orientations do not close a triangle";
    return -1;
  }
  const std::array<int, 3> order{0, succ[0], succ[succ[0]]}; // triangle loop, outward of S

  // Geometry: everything unwrapped next to a.
  const Vec3 pa = load(x.data(), pat.a), pb = pa + box.delta(pa, load(x.data(), pat.b));
  const Vec3 mid = 0.5 * (pa + pb);
  Vec3 normal = (1.0 / norm(pb - pa)) * (pb - pa); // out of A
  if (!from_a) normal = -normal;                   // out of S
  const Vec3 e1 = perpendicular(normal), e2 = cross(normal, e1);
  // Keep each new vertex on the side of its polygon P_k: fit the rotation of a regular
  // triangle (counterclockwise about `normal`) to the directions of (a_k + b_k) / 2.
  constexpr double third = 2.0 * std::numbers::pi / 3.0;
  double sum_sin = 0, sum_cos = 0;
  for (int n = 0; n < 3; ++n) {
    const int k = order[n];
    const Vec3 wa = box.delta(mid, load(x.data(), pat.a_next[k])), wb = box.delta(mid, load(x.data(), pat.b_next[k]));
    const Vec3 w = 0.5 * (wa + wb);
    const double angle = std::atan2(dot(w, e2), dot(w, e1)) - n * third;
    sum_sin += std::sin(angle);
    sum_cos += std::cos(angle);
  }
  const double offset = std::atan2(sum_sin, sum_cos), radius = new_length / std::sqrt(3.0);

  const std::array<int, 3> tid{pat.a, pat.b, mesh.num_vertices};
  mesh.num_vertices += 1;
  x.resize(3 * mesh.num_vertices);
  for (int n = 0; n < 3; ++n) {
    const double angle = offset + n * third;
    store(x, tid[order[n]], mid + radius * (std::cos(angle) * e1 + std::sin(angle) * e2));
  }

  std::vector<std::pair<int, std::vector<int>>> loops;
  for (int k = 0; k < 3; ++k) loops.emplace_back(pat.around[k], merge_edge(loop_copy(mesh, pat.around[k]), pat.a, pat.b, tid[k]));
  for (int end = 0; end < 2; ++end) {
    const int v = end == 0 ? pat.a : pat.b;
    const auto &end_caps = end == 0 ? pat.a_caps : pat.b_caps;
    const auto &end_next = end == 0 ? pat.a_next : pat.b_next;
    for (int p : end_caps) {
      const auto nb = loop_neighbours(mesh, p, v);
      loops.emplace_back(p, split_vertex(loop_copy(mesh, p), v, tid[index_of(end_next, nb[0])], tid[index_of(end_next, nb[1])]));
    }
  }
  const std::vector<int> touched = loop_vertices(mesh, loops); // the triangle's vertices are in the new loops
  replace_loops(mesh, loops);
  const int triangle = mesh.add_polygon({tid[order[0]], tid[order[1]], tid[order[2]]});
  add_polygon_to_cell(mesh, side_cell, triangle, 1);
  const int other_cell = from_a ? pat.cell_b : pat.cell_a;
  if (other_cell >= 0) add_polygon_to_cell(mesh, other_cell, triangle, -1);
  mesh.refresh_incidence(touched);
  return triangle;
}

int apply_h_to_i(const Box &box, const TrianglePattern &pat, double new_length, VertexMesh &mesh, std::vector<double> &x)
{
  // Centroid and outward normal of X at the triangle, unwrapped next to t_0.
  const Vec3 p0 = load(x.data(), pat.t[0]);
  const Vec3 p1 = p0 + box.delta(p0, load(x.data(), pat.t[1])), p2 = p0 + box.delta(p0, load(x.data(), pat.t[2]));
  const Vec3 centroid = (1.0 / 3.0) * (p0 + p1 + p2);
  Vec3 normal = cross(p1 - p0, p2 - p0);
  normal = (sign_in_cell(mesh, pat.cell_x, pat.triangle) / norm(normal)) * normal;
  const int a = pat.t[0], b = pat.t[1]; // a on the X side
  store(x, a, centroid - 0.5 * new_length * normal);
  store(x, b, centroid + 0.5 * new_length * normal);

  std::vector<std::pair<int, std::vector<int>>> loops;
  for (int k = 0; k < 3; ++k) {
    const int p = pat.sides[k], v = pat.t[k];
    const bool x_first = loop_neighbours(mesh, p, v)[0] == pat.x_next[k];
    loops.emplace_back(p, split_vertex(loop_copy(mesh, p), v, x_first ? a : b, x_first ? b : a));
  }
  for (int m = 0; m < 3; ++m) {
    const int u = pat.t[m], w = pat.t[(m + 1) % 3];
    loops.emplace_back(pat.x_caps[m], merge_edge(loop_copy(mesh, pat.x_caps[m]), u, w, a));
    loops.emplace_back(pat.y_caps[m], merge_edge(loop_copy(mesh, pat.y_caps[m]), u, w, b));
  }
  const std::vector<int> touched = loop_vertices(mesh, loops); // with t_2, which the moved vertex takes over
  replace_loops(mesh, loops);
  remove_polygon(mesh, pat.triangle);
  const int moved = remove_vertex(mesh, x, pat.t[2]);
  mesh.refresh_incidence(touched);
  return moved;
}

int dissolve_vertex(const VertexPolygons &vp, int v, VertexMesh &mesh, std::vector<double> &x, std::string *reason)
{
  std::vector<int> neighbours;
  for (int i = 0; i < vp.count(v); ++i) {
    const int p = vp.of(v)[i];
    if (mesh.polygon_size(p) < 4) {
      *reason = "dissolve: a polygon through the two-edge vertex is a triangle";
      return -1;
    }
    for (int u : loop_neighbours(mesh, p, v))
      if (std::find(neighbours.begin(), neighbours.end(), u) == neighbours.end()) neighbours.push_back(u);
  }
  if (neighbours.size() != 2) {
    *reason = "dissolve: not a two-edge vertex";
    return -1;
  }
  std::vector<std::pair<int, std::vector<int>>> loops;
  for (int i = 0; i < vp.count(v); ++i) {
    std::vector<int> loop = loop_copy(mesh, vp.of(v)[i]);
    std::erase(loop, v);
    loops.emplace_back(vp.of(v)[i], std::move(loop));
  }
  const std::vector<int> touched = loop_vertices(mesh, loops); // with v, which the moved vertex takes over
  replace_loops(mesh, loops);
  const int moved = remove_vertex(mesh, x, v);
  mesh.refresh_incidence(touched);
  return moved;
}

} // namespace sf
