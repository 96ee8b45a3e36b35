// The only translation unit that includes CGAL (it compiles slowly).
#include "tissue/voronoi_tissue.hpp"

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_cell_base_with_info_3.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <unordered_map>

#include "core/error.hpp"
#include "core/rng.hpp"

namespace sf {

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_with_info_3<int, K>; // seed index
using Cb = CGAL::Triangulation_cell_base_with_info_3<int, K, CGAL::Delaunay_triangulation_cell_base_3<K>>; // mesh vertex or -1
using Delaunay = CGAL::Delaunay_triangulation_3<K, CGAL::Triangulation_data_structure_3<Vb, Cb>>;
using Point = K::Point_3;
using VertexHandle = Delaunay::Vertex_handle;
using CellHandle = Delaunay::Cell_handle;

// Seeds at density 1, uniform in the cube [-h, h]^3 (round((2h)^3) of them), triangulated.
// Returns the vertex handles by seed index.
std::vector<VertexHandle> triangulate_cube(Rng &rng, double h, Delaunay &dt)
{
  const auto count = static_cast<long>(std::llround(8.0 * h * h * h));
  std::vector<std::pair<Point, int>> seeds(count);
  for (long i = 0; i < count; ++i) {
    const double x = rng.uniform(-h, h), y = rng.uniform(-h, h), z = rng.uniform(-h, h);
    seeds[i] = {Point(x, y, z), static_cast<int>(i)};
  }
  dt.insert(seeds.begin(), seeds.end());
  std::vector<VertexHandle> by_seed(count);
  for (VertexHandle v : dt.finite_vertex_handles()) by_seed[v->info()] = v;
  for (long i = 0; i < count; ++i)
    if (by_seed[i] == VertexHandle()) throw InputError("Voronoi tissue: two seed points coincide");
  return by_seed;
}

// Throws when the Voronoi cell of v is unbounded (v touches an infinite tetrahedron).
void require_bounded(const Delaunay &dt, VertexHandle v, const std::string &where)
{
  std::vector<CellHandle> cells;
  dt.incident_cells(v, std::back_inserter(cells));
  for (CellHandle c : cells)
    if (dt.is_infinite(c))
      throw InputError(where + ": the Voronoi cell of seed " + std::to_string(v->info()) +
                       " touches the convex hull of the seeds (unbounded); enlarge the margin");
}

double distance2(const Point &p) { return p.x() * p.x() + p.y() * p.y() + p.z() * p.z(); }

// Appends the cells of one spheroid (seeds within `radius` of the origin of dt) to `t`.
class SpheroidExtractor {
public:
  SpheroidExtractor(Delaunay &dt, VoronoiTissue &t, Vec3 centre, int spheroid)
    : dt_(dt), t_(t), centre_(centre), spheroid_(spheroid)
  {
  }

  void run(const std::vector<VertexHandle> &by_seed, double radius)
  {
    const std::string where = "Voronoi tissue, spheroid " + std::to_string(spheroid_);
    cell_of_seed_.assign(by_seed.size(), -1);
    std::vector<VertexHandle> kept;
    for (VertexHandle v : by_seed)
      if (distance2(v->point()) < radius * radius) {
        cell_of_seed_[v->info()] = t_.mesh.num_cells() + static_cast<int>(kept.size());
        kept.push_back(v);
      }
    if (kept.empty()) throw InputError(where + ": no seed lies within the radius");
    for (VertexHandle v : kept) {
      require_bounded(dt_, v, where);
      add_cell(v);
    }
  }

private:
  // The cell of seed v: one polygon per Delaunay edge (v, w); a polygon shared with an
  // already created cell is reused with the opposite sign.
  void add_cell(VertexHandle v)
  {
    std::vector<VertexHandle> neighbours;
    dt_.finite_adjacent_vertices(v, std::back_inserter(neighbours));
    std::sort(neighbours.begin(), neighbours.end(), [](VertexHandle a, VertexHandle b) { return a->info() < b->info(); });
    std::vector<int> polygons;
    std::vector<std::int8_t> signs;
    const int cell = cell_of_seed_[v->info()];
    for (VertexHandle w : neighbours) {
      const int other = cell_of_seed_[w->info()];
      if (other >= 0 && other < cell) {
        polygons.push_back(shared_.at(key(other, cell)));
        signs.push_back(-1);
        continue;
      }
      const int p = t_.mesh.add_polygon(dual_loop(v, w));
      if (other >= 0) shared_[key(cell, other)] = p;
      polygons.push_back(p);
      signs.push_back(1);
    }
    t_.mesh.add_cell(polygons, signs);
    t_.cell_spheroid.push_back(spheroid_);
    const Point &s = v->point();
    t_.cell_seeds.push_back(centre_ + Vec3{s.x(), s.y(), s.z()});
  }

  // Voronoi polygon dual to the Delaunay edge (v, w): circumcentres of the tetrahedra around
  // the edge in circulator order, oriented so that its normal points from v towards w.
  std::vector<int> dual_loop(VertexHandle v, VertexHandle w)
  {
    std::vector<CellHandle> ring;
    CellHandle start;
    int iv = -1, iw = -1;
    std::vector<CellHandle> around;
    dt_.incident_cells(v, std::back_inserter(around));
    for (CellHandle c : around)
      if (c->has_vertex(w, iw)) {
        start = c;
        iv = c->index(v);
        break;
      }
    auto circ = dt_.incident_cells(Delaunay::Edge(start, iv, iw)), end = circ;
    do ring.push_back(circ); while (++circ != end);
    // Tetrahedron ring[0] = (v, w, a, b) with b shared with ring[1]: the ring turns
    // counterclockwise about w - v exactly when orientation(v, w, a, b) is positive.
    VertexHandle a, b;
    for (int i = 0; i < 4; ++i) {
      const VertexHandle u = ring[0]->vertex(i);
      if (u == v || u == w) continue;
      (ring[1]->has_vertex(u) ? b : a) = u;
    }
    if (CGAL::orientation(v->point(), w->point(), a->point(), b->point()) != CGAL::POSITIVE) std::reverse(ring.begin(), ring.end());
    std::vector<int> loop;
    for (CellHandle c : ring) loop.push_back(vertex_of(c));
    return loop;
  }

  int vertex_of(CellHandle c)
  {
    if (c->info() < 0) {
      c->info() = t_.mesh.num_vertices++;
      const Point p = dt_.dual(c); // circumcentre
      for (double coordinate : {p.x() + centre_.x, p.y() + centre_.y, p.z() + centre_.z}) t_.positions.push_back(coordinate);
    }
    return c->info();
  }

  static std::uint64_t key(int a, int b) { return (static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint32_t>(b); }

  Delaunay &dt_; // cell info: mesh vertex of each tetrahedron (assigned here)
  VoronoiTissue &t_;
  Vec3 centre_;
  int spheroid_;
  std::vector<int> cell_of_seed_;                // global cell index of each kept seed, else -1
  std::unordered_map<std::uint64_t, int> shared_; // (lower cell, higher cell) -> polygon
};

void check_placements(const Box &box, const std::vector<SpheroidPlacement> &spheroids, double margin)
{
  if (spheroids.empty()) throw InputError("Voronoi tissue: no spheroid given");
  if (!(margin >= 3.0)) throw InputError("Voronoi tissue: margin " + std::to_string(margin) + " is below 3");
  for (std::size_t i = 0; i < spheroids.size(); ++i) {
    if (!(spheroids[i].radius > 0))
      throw InputError("Voronoi tissue: spheroid " + std::to_string(i) + " has radius " + std::to_string(spheroids[i].radius));
    for (std::size_t j = 0; j < i; ++j)
      if (norm(box.delta(spheroids[j].centre, spheroids[i].centre)) < spheroids[i].radius + spheroids[j].radius)
        throw InputError("Voronoi tissue: spheroids " + std::to_string(j) + " and " + std::to_string(i) + " overlap");
  }
}

} // namespace

VoronoiTissue build_voronoi_tissue(const Box &box, const std::vector<SpheroidPlacement> &spheroids, std::uint64_t seed,
                                   double margin)
{
  check_placements(box, spheroids, margin);
  Rng rng = make_rng(seed, Stream::Tissue);
  VoronoiTissue t;
  for (std::size_t s = 0; s < spheroids.size(); ++s) {
    Delaunay dt;
    const auto by_seed = triangulate_cube(rng, spheroids[s].radius + margin, dt);
    for (CellHandle c : dt.all_cell_handles()) c->info() = -1;
    SpheroidExtractor(dt, t, spheroids[s].centre, static_cast<int>(s)).run(by_seed, spheroids[s].radius);
  }
  t.mesh.build_incidence();
  if (const std::string error = t.mesh.validate(); !error.empty())
    throw InputError("Voronoi tissue: generated mesh is invalid: " + error);
  return t;
}

double bulk_faces_per_cell(std::uint64_t seed, double side, double margin)
{
  if (!(side > 2 * margin)) throw InputError("bulk_faces_per_cell: side must exceed twice the margin");
  Rng rng = make_rng(seed, Stream::Tissue);
  Delaunay dt;
  const double h = 0.5 * side, inner = h - margin;
  long faces = 0, cells = 0;
  for (VertexHandle v : triangulate_cube(rng, h, dt)) {
    const Point &p = v->point();
    if (std::max({std::fabs(p.x()), std::fabs(p.y()), std::fabs(p.z())}) > inner) continue;
    require_bounded(dt, v, "bulk_faces_per_cell");
    std::vector<VertexHandle> neighbours;
    dt.finite_adjacent_vertices(v, std::back_inserter(neighbours));
    faces += static_cast<long>(neighbours.size());
    ++cells;
  }
  return static_cast<double>(faces) / static_cast<double>(cells);
}

} // namespace sf
