#include "interface/linker_assignment.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sf {

namespace {
struct Proposal {
  double distance;
  int node, polygon;
  bool operator<(const Proposal &o) const
  {
    if (distance != o.distance) return distance < o.distance;
    return node != o.node ? node < o.node : polygon < o.polygon;
  }
};
} // namespace

std::vector<std::array<int, 2>> assign_linkers(const MeshPositions &m, const std::vector<int> &eligible, int wanted,
                                               const AssignmentRule &rule, LinkerOccupancy &occupancy)
{
  const VertexMesh &mesh = m.mesh;
  std::vector<int> polygons; // valid exterior polygons and their centroids
  std::vector<Vec3> centroids;
  for (int p = 0; p < mesh.num_polygons(); ++p)
    if (mesh.exterior[p] && polygon_defect(m, p, rule.validity) == PolygonDefect::None) {
      polygons.push_back(p);
      centroids.push_back(polygon_centroid(m, p));
    }
  auto available = [&](int p) { return !occupancy.polygon_taken[p] && !occupancy.cell_taken[mesh.polygon_cells[p][0]]; };

  std::vector<std::array<int, 2>> accepted;
  while (static_cast<int>(accepted.size()) < wanted) {
    std::vector<Proposal> proposals;
    for (int node : eligible) {
      if (occupancy.node_taken[node]) continue;
      Proposal best{std::numeric_limits<double>::infinity(), node, -1};
      for (std::size_t k = 0; k < polygons.size(); ++k) {
        if (!available(polygons[k])) continue;
        const double d = norm(m.box.delta(load(m.x, node), centroids[k]));
        if (d <= rule.max_distance && Proposal{d, node, polygons[k]} < best) best = {d, node, polygons[k]};
      }
      if (best.polygon >= 0) proposals.push_back(best);
    }
    std::sort(proposals.begin(), proposals.end());
    const std::size_t before = accepted.size();
    for (const Proposal &p : proposals) {
      if (static_cast<int>(accepted.size()) == wanted) break;
      if (occupancy.node_taken[p.node] || !available(p.polygon)) continue;
      occupancy.node_taken[p.node] = 1;
      occupancy.polygon_taken[p.polygon] = 1;
      occupancy.cell_taken[mesh.polygon_cells[p.polygon][0]] = 1;
      accepted.push_back({p.node, p.polygon});
    }
    if (accepted.size() == before) break;
  }
  return accepted;
}

int target_linker_count(const std::vector<double> &radii)
{
  double area = 0;
  for (double r : radii) area += r * r;
  return static_cast<int>(std::lround(80.0 * area / (4.77 * 4.77)));
}

} // namespace sf
