#include "tissue/mesh_geometry.hpp"

#include <vector>

#include "tissue/fan_kernels.hpp"

namespace sf {

namespace {

// Loop p of the mesh as coordinates relative to `origin` (minimum image).
std::vector<Vec3> local_polygon(const MeshPositions &m, int p, Vec3 origin)
{
  std::vector<Vec3> u(m.mesh.polygon_size(p));
  const int *v = m.mesh.polygon_loop(p);
  for (std::size_t k = 0; k < u.size(); ++k) u[k] = m.box.delta(origin, load(m.x, m.node_offset + v[k]));
  return u;
}

Vec3 first_vertex(const MeshPositions &m, int p) { return load(m.x, m.node_offset + m.mesh.polygon_loop(p)[0]); }

} // namespace

Vec3 polygon_centroid(const MeshPositions &m, int p)
{
  const Vec3 origin = first_vertex(m, p);
  const std::vector<Vec3> u = local_polygon(m, p, origin);
  return origin + loop_mean(static_cast<int>(u.size()), u.data());
}

double polygon_area(const MeshPositions &m, int p)
{
  const std::vector<Vec3> u = local_polygon(m, p, first_vertex(m, p));
  return fan_area(static_cast<int>(u.size()), u.data());
}

double cell_area(const MeshPositions &m, int c)
{
  double a = 0;
  for (int i = m.mesh.cell_offsets[c]; i < m.mesh.cell_offsets[c + 1]; ++i) a += polygon_area(m, m.mesh.cell_polygons[i]);
  return a;
}

double cell_volume(const MeshPositions &m, int c)
{
  const Vec3 origin = first_vertex(m, m.mesh.cell_polygons[m.mesh.cell_offsets[c]]);
  double v = 0;
  for (int i = m.mesh.cell_offsets[c]; i < m.mesh.cell_offsets[c + 1]; ++i) {
    const std::vector<Vec3> u = local_polygon(m, m.mesh.cell_polygons[i], origin);
    v += m.mesh.cell_signs[i] * fan_volume(static_cast<int>(u.size()), u.data());
  }
  return v;
}

Vec3 cell_vertex_mean(const MeshPositions &m, int c)
{
  const Vec3 origin = first_vertex(m, m.mesh.cell_polygons[m.mesh.cell_offsets[c]]);
  const std::vector<int> vertices = m.mesh.cell_vertices(c);
  Vec3 sum{0, 0, 0};
  for (int v : vertices) sum += m.box.delta(origin, load(m.x, m.node_offset + v));
  return origin + (1.0 / static_cast<double>(vertices.size())) * sum;
}

} // namespace sf
