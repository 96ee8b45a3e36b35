#include "tissue/tissue_cut.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.hpp"
#include "tissue/mesh_geometry.hpp"

namespace sf {

std::vector<int> append_sphere_cut(const Box &box, const VertexMesh &mesh, const std::vector<double> &x, Vec3 from, double radius,
                                   Vec3 to, VertexMesh &out, std::vector<double> &out_x)
{
  const MeshPositions bulk{mesh, box, x.data()};
  std::vector<int> kept;
  for (int c = 0; c < mesh.num_cells(); ++c)
    if (norm(box.delta(from, cell_vertex_mean(bulk, c))) < radius) kept.push_back(c);
  if (kept.empty()) throw InputError("tissue cut: no cell lies within radius " + std::to_string(radius));

  std::vector<int> new_polygon(mesh.num_polygons(), -1), new_vertex(mesh.num_vertices, -1);
  for (int c : kept) {
    std::vector<int> polygons;
    std::vector<std::int8_t> signs;
    for (int i = mesh.cell_offsets[c]; i < mesh.cell_offsets[c + 1]; ++i) {
      const int p = mesh.cell_polygons[i];
      if (new_polygon[p] < 0) {
        std::vector<int> loop;
        for (int k = 0; k < mesh.polygon_size(p); ++k) {
          const int old = mesh.polygon_loop(p)[k];
          if (new_vertex[old] < 0) {
            new_vertex[old] = out.num_vertices++;
            const Vec3 d = box.delta(from, load(x.data(), old));
            if (std::max({std::fabs(d.x), std::fabs(d.y), std::fabs(d.z)}) >= 0.5 * box.L)
              throw InputError("tissue cut: a cell within radius " + std::to_string(radius) + " reaches half the bulk box (side " +
                               std::to_string(box.L) + "); the bulk tissue is too small for the radius");
            for (double coordinate : {to.x + d.x, to.y + d.y, to.z + d.z}) out_x.push_back(coordinate);
          }
          loop.push_back(new_vertex[old]);
        }
        new_polygon[p] = out.add_polygon(loop);
      }
      polygons.push_back(new_polygon[p]);
      signs.push_back(mesh.cell_signs[i]);
    }
    out.add_cell(polygons, signs);
  }
  return kept;
}

} // namespace sf
