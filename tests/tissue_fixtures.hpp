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

} // namespace sf::test
