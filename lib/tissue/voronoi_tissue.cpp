// The only translation unit that includes CGAL (it compiles slowly).
#include "tissue/voronoi_tissue.hpp"

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_cell_base_with_info_3.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <string>
#include <unordered_map>

#include "core/error.hpp"
#include "core/rng.hpp"
#include "tissue/mesh_geometry.hpp"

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

// Periodic images are numbered 0..26, (dx + 1) * 9 + (dy + 1) * 3 + (dz + 1); 13 is the box itself.
constexpr int kHomeImage = 13;
int image_code(int dx, int dy, int dz) { return (dx + 1) * 9 + (dy + 1) * 3 + (dz + 1); }
int image_shift(int code, int axis) { return axis == 0 ? code / 9 - 1 : axis == 1 ? code / 3 % 3 - 1 : code % 3 - 1; }

// Voronoi cells of chosen Delaunay vertices as mesh cells: one polygon per Delaunay edge, one
// mesh vertex per tetrahedron. The subclass says which cell (and periodic image) a Delaunay
// vertex stands for, and makes the mesh vertex of a tetrahedron.
class DualExtractor {
public:
  virtual ~DualExtractor() = default;

protected:
  struct CellRef {
    int cell;  // -1: not a kept cell (the polygon towards it is exterior)
    int image; // periodic image the vertex lies in (kHomeImage without periodicity)
  };

  DualExtractor(Delaunay &dt, VoronoiTissue &t) : dt_(dt), t_(t) {}
  virtual CellRef cell_ref(VertexHandle w) const = 0;
  virtual int new_vertex(CellHandle c) = 0; // called once per tetrahedron

  // The cell of v (which lies in the box itself): a polygon shared with an already created cell
  // is reused with the opposite sign.
  void add_cell(VertexHandle v, Vec3 seed, int spheroid, const std::string &where)
  {
    std::vector<VertexHandle> neighbours;
    dt_.finite_adjacent_vertices(v, std::back_inserter(neighbours));
    std::sort(neighbours.begin(), neighbours.end(), [](VertexHandle a, VertexHandle b) { return a->info() < b->info(); });
    std::vector<int> polygons;
    std::vector<std::int8_t> signs;
    const int cell = cell_ref(v).cell;
    for (VertexHandle w : neighbours) {
      const CellRef other = cell_ref(w);
      if (other.cell == cell) throw InputError(where + ": a cell touches its own periodic image (the box is too small)");
      if (other.cell < 0) {
        polygons.push_back(t_.mesh.add_polygon(dual_loop(v, w)));
        signs.push_back(1);
        continue;
      }
      // The shift of the higher cell relative to the lower one names the polygon.
      const int shift = other.cell > cell ? other.image : 2 * kHomeImage - other.image;
      const std::uint64_t key = (static_cast<std::uint64_t>(std::min(cell, other.cell)) << 36) |
                                (static_cast<std::uint64_t>(std::max(cell, other.cell)) << 8) | static_cast<std::uint64_t>(shift);
      if (const auto found = shared_.find(key); found != shared_.end()) {
        polygons.push_back(found->second);
        signs.push_back(-1);
        continue;
      }
      const int p = t_.mesh.add_polygon(dual_loop(v, w));
      shared_[key] = p;
      polygons.push_back(p);
      signs.push_back(1);
    }
    t_.mesh.add_cell(polygons, signs);
    t_.cell_spheroid.push_back(spheroid);
    t_.cell_seeds.push_back(seed);
  }

  Delaunay &dt_; // cell info: mesh vertex of each tetrahedron (assigned here)
  VoronoiTissue &t_;

private:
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
    for (CellHandle c : ring) {
      if (c->info() < 0) c->info() = new_vertex(c);
      loop.push_back(c->info());
    }
    return loop;
  }

  std::unordered_map<std::uint64_t, int> shared_; // (lower cell, higher cell, image shift) -> polygon
};

// Appends the cells of one spheroid (seeds within `radius` of the origin of dt) to `t`.
class SpheroidExtractor : DualExtractor {
public:
  SpheroidExtractor(Delaunay &dt, VoronoiTissue &t, Vec3 centre, int spheroid) : DualExtractor(dt, t), centre_(centre), spheroid_(spheroid) {}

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
      const Point &s = v->point();
      add_cell(v, centre_ + Vec3{s.x(), s.y(), s.z()}, spheroid_, where);
    }
  }

private:
  CellRef cell_ref(VertexHandle w) const override { return {cell_of_seed_[w->info()], kHomeImage}; }

  int new_vertex(CellHandle c) override
  {
    const Point p = dt_.dual(c); // circumcentre
    for (double coordinate : {p.x() + centre_.x, p.y() + centre_.y, p.z() + centre_.z}) t_.positions.push_back(coordinate);
    return t_.mesh.num_vertices++;
  }

  Vec3 centre_;
  int spheroid_;
  std::vector<int> cell_of_seed_; // global cell index of each kept seed, else -1
};

// A bulk tissue periodic in x, y and z: the n seeds in the box and their images near it
// (vertex info = image * n + seed) are triangulated together; every seed is a cell, and
// tetrahedra that are periodic images of each other are one mesh vertex.
class PeriodicExtractor : DualExtractor {
public:
  PeriodicExtractor(Delaunay &dt, VoronoiTissue &t, int seeds) : DualExtractor(dt, t), seeds_(seeds) {}

  void run(const std::vector<VertexHandle> &home)
  {
    for (VertexHandle v : home) {
      require_bounded(dt_, v, "periodic bulk tissue");
      const Point &s = v->point();
      add_cell(v, Vec3{s.x(), s.y(), s.z()}, 0, "periodic bulk tissue");
    }
  }

private:
  CellRef cell_ref(VertexHandle w) const override { return {w->info() % seeds_, w->info() / seeds_}; }

  // The translation class of a tetrahedron: its (seed, shift) vertices relative to one vertex of
  // the lowest seed, sorted; the smallest such list over the choices of that vertex.
  std::array<std::int64_t, 4> translation_key(CellHandle c) const
  {
    std::array<CellRef, 4> refs;
    for (int i = 0; i < 4; ++i) refs[i] = cell_ref(c->vertex(i));
    const int lowest = std::min({refs[0].cell, refs[1].cell, refs[2].cell, refs[3].cell});
    std::array<std::int64_t, 4> best{};
    bool first = true;
    for (const CellRef &origin : refs) {
      if (origin.cell != lowest) continue;
      std::array<std::int64_t, 4> key;
      for (int i = 0; i < 4; ++i) {
        std::int64_t code = 0;
        for (int axis = 0; axis < 3; ++axis) code = 5 * code + (image_shift(refs[i].image, axis) - image_shift(origin.image, axis) + 2);
        key[i] = 125 * static_cast<std::int64_t>(refs[i].cell) + code;
      }
      std::sort(key.begin(), key.end());
      if (first || key < best) best = key;
      first = false;
    }
    return best;
  }

  int new_vertex(CellHandle c) override
  {
    const auto [entry, inserted] = vertex_of_class_.try_emplace(translation_key(c), t_.mesh.num_vertices);
    if (!inserted) return entry->second;
    const Point p = dt_.dual(c); // circumcentre, wherever this image of the tetrahedron lies
    for (double coordinate : {p.x(), p.y(), p.z()}) t_.positions.push_back(coordinate);
    return t_.mesh.num_vertices++;
  }

  int seeds_;
  std::map<std::array<std::int64_t, 4>, int> vertex_of_class_;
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

VoronoiTissue build_periodic_bulk_tissue(const Box &box, std::uint64_t seed)
{
  if (!box.periodic_z) throw InputError("periodic bulk tissue: the box must be periodic in z as well");
  if (!(box.L >= 5)) throw InputError("periodic bulk tissue: box side " + std::to_string(box.L) + " is below 5 cells");
  const double half = 0.5 * box.L, reach = half + std::min(3.0, box.L); // images within 3 of the box are triangulated
  const auto count = static_cast<int>(std::llround(box.L * box.L * box.L));
  Rng rng = make_rng(seed, Stream::Tissue);
  std::vector<Point> home(count);
  for (Point &p : home) {
    const double x = rng.uniform(-half, half), y = rng.uniform(-half, half), z = rng.uniform(-half, half);
    p = Point(x, y, z);
  }
  std::vector<std::pair<Point, int>> points;
  for (int dx = -1; dx <= 1; ++dx)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dz = -1; dz <= 1; ++dz)
        for (int i = 0; i < count; ++i) {
          const Point p(home[i].x() + dx * box.L, home[i].y() + dy * box.L, home[i].z() + dz * box.L);
          if (std::max({std::fabs(p.x()), std::fabs(p.y()), std::fabs(p.z())}) < reach) points.push_back({p, image_code(dx, dy, dz) * count + i});
        }
  Delaunay dt;
  dt.insert(points.begin(), points.end());
  std::vector<VertexHandle> home_vertices(count);
  for (VertexHandle v : dt.finite_vertex_handles())
    if (v->info() / count == kHomeImage) home_vertices[v->info() % count] = v;
  for (int i = 0; i < count; ++i)
    if (home_vertices[i] == VertexHandle()) throw InputError("periodic bulk tissue: two seed points coincide");
  for (CellHandle c : dt.all_cell_handles()) c->info() = -1;
  VoronoiTissue t;
  PeriodicExtractor(dt, t, count).run(home_vertices);
  t.mesh.build_incidence();
  if (const std::string error = t.mesh.validate(); !error.empty())
    throw InputError("periodic bulk tissue: generated mesh is invalid: " + error);
  // Minimum-image geometry needs every cell shorter than L/2; a cell that is not measures a
  // wrong volume, and then the volumes do not tile the box.
  const MeshPositions mp{t.mesh, box, t.positions.data()};
  double total = 0;
  for (int c = 0; c < t.mesh.num_cells(); ++c) total += cell_volume(mp, c);
  if (std::fabs(total - count) > 1e-9 * count)
    throw InputError("periodic bulk tissue: box side " + std::to_string(box.L) + " is too small (a cell spans half the box)");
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
