#pragma once
// A prepared Voronoi spheroid and the helpers that force a chosen reconnection on it, shared by
// the reconnection and linker tests.
#include <gtest/gtest.h>

#include <functional>
#include <vector>

#include "tissue/reconnection.hpp"
#include "tissue/reconnection_pattern.hpp"
#include "tissue/reconnection_surface.hpp"
#include "tissue/voronoi_tissue.hpp"

namespace sf::test {

inline const Box kBox;

struct Tissue {
  VertexMesh mesh;
  std::vector<double> x;
};

inline const double kThreshold = 0.02;
inline const double kVolumeJump = 0.02, kAreaJump = 0.1; // largest change of a cell in one reconnection

// Voronoi spheroid with merged surface patches, after one sweep that removes the elements the
// Voronoi construction left below the threshold (so that a test sweep sees only its own).
inline Tissue prepared_spheroid(double radius, std::uint64_t seed)
{
  VoronoiTissue t = build_voronoi_tissue(kBox, {{{0, 0, 0}, radius}}, seed);
  merge_exterior_patches(t.mesh, t.positions);
  Reconnector({kThreshold, 1.5}).sweep(kBox, t.mesh, t.positions);
  return {std::move(t.mesh), std::move(t.positions)};
}

inline double distance(const Tissue &t, int a, int b) { return norm(kBox.delta(load(t.x.data(), a), load(t.x.data(), b))); }

// Moves the given vertices towards their centroid by `factor`.
inline void shrink(Tissue &t, const std::vector<int> &vertices, double factor)
{
  Vec3 centre{};
  for (int v : vertices) centre += (1.0 / vertices.size()) * load(t.x.data(), v);
  for (int v : vertices)
    for (int c = 0; c < 3; ++c) t.x[3 * v + c] = centre[c] + factor * (t.x[3 * v + c] - centre[c]);
}

// First edge of length in [threshold, 3 threshold] whose I->H pattern is generic and satisfies
// `wanted`: shrinking it below the threshold keeps its polygons nearly planar.
inline EdgePattern find_edge(const Tissue &t, const std::function<bool(const EdgePattern &)> &wanted)
{
  const VertexPolygons vp = vertex_polygons(t.mesh);
  for (const auto &e : t.mesh.edges) {
    EdgePattern p;
    const double length = norm(kBox.delta(load(t.x.data(), e[0]), load(t.x.data(), e[1])));
    if (length < kThreshold || length > 3 * kThreshold) continue;
    if (find_edge_pattern(t.mesh, vp, e[0], e[1], &p).empty() && wanted(p)) return p;
  }
  ADD_FAILURE() << "no edge with the wanted pattern";
  return {};
}

} // namespace sf::test
