#include "tissue/cell_observables.hpp"

#include <cmath>

namespace sf {

namespace {
// Cell vertices are measured from the first vertex of the cell's first polygon (as in
// mesh_geometry), so cells that cross the periodic boundary stay whole.
Vec3 cell_reference(const MeshPositions &m, int c)
{
  return load(m.x, m.node_offset + m.mesh.polygon_loop(m.mesh.cell_polygons[m.mesh.cell_offsets[c]])[0]);
}

Vec3 unwrapped(const MeshPositions &m, Vec3 ref, int vertex) { return m.box.delta(ref, load(m.x, m.node_offset + vertex)); }

// Polygon centroid (vertex mean) next to the cell's reference position.
Vec3 centroid_of(const MeshPositions &m, Vec3 ref, int p) { return m.box.delta(ref, polygon_centroid(m, p)); }

double pressure_of(const CellMechanics &mech, double volume) { return 2.0 * mech.k_v * (volume - mech.v0); }
} // namespace

Sym3 cell_stress(const MeshPositions &m, int c, const CellMechanics &mech, double *volume, double *area)
{
  const VertexMesh &mesh = m.mesh;
  const Vec3 ref = cell_reference(m, c);
  *volume = cell_volume(m, c);
  *area = cell_area(m, c);
  const double tension_bulk = 2.0 * mech.k_a * (*area - mech.a0());
  Sym3 s{};
  for (int f = mesh.cell_offsets[c]; f < mesh.cell_offsets[c + 1]; ++f) {
    const int p = mesh.cell_polygons[f];
    const double tension = tension_bulk + (mesh.exterior[p] ? mech.gamma : 0.0);
    const Vec3 centre = centroid_of(m, ref, p);
    const int n = mesh.polygon_size(p);
    const int *loop = mesh.polygon_loop(p);
    for (int k = 0, i = n - 1; k < n; i = k++) {
      const Vec3 a = 0.5 * cross(unwrapped(m, ref, loop[i]) - centre, unwrapped(m, ref, loop[k]) - centre);
      const double len = norm(a); // triangle area A_t; a = A_t n_t
      for (int d = 0; d < 3; ++d) s[4 * d] += tension * len;
      add_outer(s, -tension / len, a, a);
    }
  }
  const double pressure = pressure_of(mech, *volume);
  for (double &v : s) v /= *volume;
  for (int d = 0; d < 3; ++d) s[4 * d] += pressure;
  return s;
}

double maximum_shear_stress(const Sym3 &stress)
{
  const auto l = sym3_eigenvalues(stress);
  return 0.5 * (l[2] - l[0]);
}

Sym3 cell_shape_tensor(const MeshPositions &m, int c)
{
  const VertexMesh &mesh = m.mesh;
  const Vec3 ref = cell_reference(m, c);
  std::vector<Vec3> points;
  for (int f = mesh.cell_offsets[c]; f < mesh.cell_offsets[c + 1]; ++f) points.push_back(centroid_of(m, ref, mesh.cell_polygons[f]));
  for (int v : mesh.cell_vertices(c)) points.push_back(unwrapped(m, ref, v));
  Vec3 centre;
  for (const Vec3 &q : points) centre += q;
  centre = (1.0 / points.size()) * centre;
  Sym3 s{};
  for (const Vec3 &q : points) add_outer(s, 1.0 / points.size(), q - centre, q - centre);
  return s;
}

double shape_anisotropy(const Sym3 &shape)
{
  const auto l = sym3_eigenvalues(shape);
  const double trace = l[0] + l[1] + l[2];
  const double a = l[2] - 0.5 * (l[0] + l[1]), b = l[1] - l[0];
  return (a * a + 0.75 * b * b) / (trace * trace);
}

std::vector<int> cell_layers(const VertexMesh &mesh)
{
  std::vector<int> layer(mesh.num_cells(), 0);
  std::vector<int> shell;
  for (int p = 0; p < mesh.num_polygons(); ++p)
    if (mesh.exterior[p] && layer[mesh.polygon_cells[p][0]] == 0) {
      layer[mesh.polygon_cells[p][0]] = 1;
      shell.push_back(mesh.polygon_cells[p][0]);
    }
  // Peel shell after shell: the next shell is every unassigned neighbour of the current one.
  for (int depth = 2; !shell.empty(); ++depth) {
    std::vector<int> next;
    for (int c : shell)
      for (int f = mesh.cell_offsets[c]; f < mesh.cell_offsets[c + 1]; ++f) {
        const auto cells = mesh.polygon_cells[mesh.cell_polygons[f]];
        const int other = cells[0] == c ? cells[1] : cells[0];
        if (other >= 0 && layer[other] == 0) {
          layer[other] = depth;
          next.push_back(other);
        }
      }
    shell.swap(next);
  }
  return layer;
}

CellTable measure_cells(const MeshPositions &m, const CellMechanics &mech)
{
  CellTable t;
  for (int c = 0; c < m.mesh.num_cells(); ++c) {
    double v, a;
    t.stress.push_back(cell_stress(m, c, mech, &v, &a));
    t.volume.push_back(v);
    t.area.push_back(a);
    t.shape_index.push_back(shape_index(a, v));
    t.pressure.push_back(pressure_of(mech, v));
    t.tau_max.push_back(maximum_shear_stress(t.stress.back()));
    t.shape.push_back(cell_shape_tensor(m, c));
    t.anisotropy.push_back(shape_anisotropy(t.shape.back()));
  }
  t.layer = cell_layers(m.mesh);
  return t;
}

} // namespace sf
