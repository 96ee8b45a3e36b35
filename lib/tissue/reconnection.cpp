#include "tissue/reconnection.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/error.hpp"
#include "tissue/reconnection_moves.hpp"

namespace sf {

namespace {

double edge_length(const Box &box, const std::vector<double> &x, int a, int b)
{
  return norm(box.delta(load(x.data(), a), load(x.data(), b)));
}

double seconds_since(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The contact an I->H makes (its end cells) or an H->I breaks (the triangle's cells), outside = -1.
std::array<int, 2> contact(int c0, int c1) { return {std::min(c0, c1), std::max(c0, c1)}; }

} // namespace

Reconnector::Reconnector(ReconnectionSpec spec) : spec_(spec)
{
  if (!(spec.threshold > 0)) throw InputError("reconnection threshold " + std::to_string(spec.threshold) + " must be positive");
  if (!(spec.new_length_factor > 1))
    throw InputError("reconnection new-length factor " + std::to_string(spec.new_length_factor) +
                     " must exceed 1 (new elements at the threshold flip straight back)");
  if (spec.max_per_sweep < 1) throw InputError("reconnection max_per_sweep must be at least 1");
}

std::vector<Reconnector::Candidate> Reconnector::candidates(const Box &box, const VertexMesh &mesh, const std::vector<double> &x) const
{
  std::vector<Candidate> found;
  // An edge whose squared length is above this (a margin far above rounding) is certainly not
  // shorter than the threshold: most are, and need no square root.
  const double clear_squared = spec_.threshold * spec_.threshold * (1 + 1e-9);
  for (int p = 0; p < mesh.num_polygons(); ++p) {
    if (mesh.polygon_size(p) != 3) continue;
    const int *t = mesh.polygon_loop(p);
    const double shortest = std::min({edge_length(box, x, t[0], t[1]), edge_length(box, x, t[1], t[2]), edge_length(box, x, t[2], t[0])});
    if (shortest >= spec_.threshold) continue;
    std::array<int, 3> key{t[0], t[1], t[2]};
    std::sort(key.begin(), key.end());
    found.push_back({shortest, Kind::HToI, key, p});
  }
  // A short side of a triangle is the triangle's H->I (an I->H there would leave a two-sided polygon).
  std::vector<std::uint8_t> triangle_side(mesh.edges.size(), 0);
  for (int p = 0; p < mesh.num_polygons(); ++p)
    if (mesh.polygon_size(p) == 3)
      for (int i = mesh.polygon_offsets[p]; i < mesh.polygon_offsets[p + 1]; ++i) triangle_side[mesh.polygon_edges[i]] = 1;
  std::vector<int> degree(mesh.num_vertices, 0);
  for (const auto &e : mesh.edges) {
    ++degree[e[0]];
    ++degree[e[1]];
  }
  for (std::size_t e = 0; e < mesh.edges.size(); ++e) {
    const int a = mesh.edges[e][0], b = mesh.edges[e][1];
    const Vec3 d = box.delta(load(x.data(), a), load(x.data(), b));
    const double squared = dot(d, d);
    if (squared > clear_squared) continue;
    const double length = std::sqrt(squared); // norm(d), as edge_length gives
    if (length >= spec_.threshold) continue;
    if (degree[a] == 2 || degree[b] == 2) found.push_back({length, Kind::Dissolve, {-1, a, b}, degree[a] == 2 ? a : b});
    else if (!triangle_side[e]) found.push_back({length, Kind::IToH, {-1, a, b}, -1});
  }
  // Triangles first (their edges cannot do an I->H), then edges, each by length.
  std::sort(found.begin(), found.end(), [](const Candidate &u, const Candidate &v) {
    if ((u.kind == Kind::HToI) != (v.kind == Kind::HToI)) return u.kind == Kind::HToI;
    return u.length < v.length || (u.length == v.length && u.key < v.key);
  });
  return found;
}

void Reconnector::reject(const std::string &reason, const std::string &example)
{
  ++counts_.rejected;
  for (auto &r : rejections_)
    if (r.reason == reason) {
      ++r.count;
      return;
    }
  rejections_.push_back({reason, 1, example});
}

void Reconnector::record(Kind kind, std::array<int, 2> cells)
{
  ++(kind == Kind::IToH ? counts_.i_to_h : counts_.h_to_i);
  const auto [it, inserted] = last_change_.try_emplace(cells, kind);
  if (!inserted && it->second != kind) ++counts_.reversals;
  it->second = kind;
}

bool Reconnector::attempt(const Box &box, const Candidate &c, const VertexPolygons &vp, VertexMesh &mesh, std::vector<double> &x,
                          std::array<int, 2> *moved)
{
  EdgePattern edge;
  TrianglePattern triangle;
  std::string reason;
  if (c.kind == Kind::IToH) reason = find_edge_pattern(mesh, vp, c.key[1], c.key[2], &edge);
  if (c.kind == Kind::HToI) reason = find_triangle_pattern(mesh, vp, c.element, &triangle);
  if (!reason.empty()) {
    reject(reason);
    return false;
  }
  const auto copy_start = std::chrono::steady_clock::now();
  const VertexMesh mesh_before = mesh;
  const std::vector<double> x_before = x;
  copy_seconds_ += seconds_since(copy_start);
  ++copies_;

  std::string failure;
  std::vector<int> changed; // vertices whose cells the change touched (empty: check everything)
  if (c.kind == Kind::IToH) {
    apply_i_to_h(box, edge, spec_.new_length(), mesh, x, &failure);
    changed = {edge.a, edge.b, mesh.num_vertices - 1};
  } else if (c.kind == Kind::HToI) {
    *moved = {apply_h_to_i(box, triangle, spec_.new_length(), mesh, x), triangle.t[2]};
    changed = {triangle.t[0], triangle.t[1]};
    for (int &v : changed)
      if (v == (*moved)[0]) v = (*moved)[1]; // the last vertex took the removed one's index
  } else if (const int old_index = dissolve_vertex(vp, c.element, mesh, x, &failure); old_index >= 0) {
    *moved = {old_index, c.element};
  }
  if (failure.empty()) {
    const auto validate_start = std::chrono::steady_clock::now();
    const std::string error = check_ ? check_(mesh) : changed.empty() ? mesh.validate() : mesh.validate_near(changed);
    validate_seconds_ += seconds_since(validate_start);
    if (!error.empty()) {
      const char *name[] = {"H->I", "I->H", "dissolve"};
      failure = std::string(name[static_cast<int>(c.kind)]) + ": result failed validation (rolled back)";
      reject(failure, error);
    }
  } else {
    reject(failure);
  }
  if (!failure.empty()) {
    mesh = mesh_before;
    x = x_before;
    return false;
  }
  if (c.kind == Kind::IToH) record(Kind::IToH, contact(edge.cell_a, edge.cell_b));
  if (c.kind == Kind::HToI) record(Kind::HToI, contact(triangle.cell_x, triangle.cell_y));
  if (c.kind == Kind::Dissolve) ++counts_.dissolved;
  return true;
}

int Reconnector::sweep(const Box &box, VertexMesh &mesh, std::vector<double> &x)
{
  std::vector<std::array<int, 3>> tried; // rejected in this sweep: not attempted again
  int changes = 0;
  while (changes < spec_.max_per_sweep) {
    const std::vector<Candidate> found = candidates(box, mesh, x);
    if (found.empty()) break;
    bool changed = false;
    const VertexPolygons vp = vertex_polygons(mesh);
    for (const Candidate &c : found) {
      if (std::find(tried.begin(), tried.end(), c.key) != tried.end()) continue;
      std::array<int, 2> moved{-1, -1};
      if (!attempt(box, c, vp, mesh, x, &moved)) {
        tried.push_back(c.key);
        continue;
      }
      if (moved[1] >= 0) { // vertex moved[1] was removed and moved[0] renamed to it: keep the keys current
        std::erase_if(tried, [&](const std::array<int, 3> &key) { return std::find(key.begin(), key.end(), moved[1]) != key.end(); });
        for (auto &key : tried) {
          std::replace(key.begin(), key.end(), moved[0], moved[1]);
          std::sort(key.begin(), key.end());
        }
      }
      ++changes;
      changed = true;
      break; // indices changed: rescan
    }
    if (!changed) break;
  }
  return changes;
}

} // namespace sf
