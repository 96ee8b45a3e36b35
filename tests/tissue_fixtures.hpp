#pragma once
// Hand-built vertex meshes shared by the tissue tests.
#include <vector>

#include "core/vec3.hpp"
#include "tissue/vertex_mesh.hpp"

namespace sf::test {

// Cuboid [0,a]x[0,b]x[0,c] as one cell, vertex i at ((i & 1) a, ((i >> 1) & 1) b, ((i >> 2) & 1) c);
// loops counterclockwise seen from outside, all six faces exterior.
inline VertexMesh cuboid(std::vector<double> &x, Vec3 sides = {1, 1, 1})
{
  VertexMesh m;
  m.num_vertices = 8;
  x.clear();
  for (int i = 0; i < 8; ++i)
    for (int c = 0; c < 3; ++c) x.push_back(((i >> c) & 1) * sides[c]);
  const std::vector<std::vector<int>> faces = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                               {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  std::vector<int> polygons;
  for (const auto &f : faces) polygons.push_back(m.add_polygon(f));
  m.add_cell(polygons, std::vector<std::int8_t>(6, 1));
  m.build_incidence();
  return m;
}

// A periodic tissue of n^3 unit cubes in a box of side n periodic in x, y and z: vertex
// (i, j, k) at (i, j, k) - n/2, cube (i, j, k) spans [i, i+1] x [j, j+1] x [k, k+1] - n/2 (cells
// straddling the boundary are measured through Box::delta). Each cube owns its -x, -y and -z faces
// (sign -1: the loops' normals point along +x, +y, +z); its +x, +y, +z faces are its neighbours'
// (sign +1). Every polygon is interior.
inline VertexMesh periodic_cubes(int n, std::vector<double> &x)
{
  VertexMesh m;
  m.num_vertices = n * n * n;
  auto vertex = [n](int i, int j, int k) { return ((i % n) * n + j % n) * n + k % n; };
  x.clear();
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k)
        for (int c : {i, j, k}) x.push_back(c - 0.5 * n);
  // Face of cube (i, j, k) normal to `axis` at its low side, counterclockwise about +axis.
  std::vector<int> face(3 * n * n * n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        const int v = vertex(i, j, k);
        face[3 * v + 0] = m.add_polygon({vertex(i, j, k), vertex(i, j + 1, k), vertex(i, j + 1, k + 1), vertex(i, j, k + 1)});
        face[3 * v + 1] = m.add_polygon({vertex(i, j, k), vertex(i, j, k + 1), vertex(i + 1, j, k + 1), vertex(i + 1, j, k)});
        face[3 * v + 2] = m.add_polygon({vertex(i, j, k), vertex(i + 1, j, k), vertex(i + 1, j + 1, k), vertex(i, j + 1, k)});
      }
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        const int v = vertex(i, j, k);
        m.add_cell({face[3 * v], face[3 * v + 1], face[3 * v + 2], face[3 * vertex(i + 1, j, k)], face[3 * vertex(i, j + 1, k) + 1],
                    face[3 * vertex(i, j, k + 1) + 2]},
                   {-1, -1, -1, 1, 1, 1});
      }
  m.build_incidence();
  return m;
}

} // namespace sf::test
