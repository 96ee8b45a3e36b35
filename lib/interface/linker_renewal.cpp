#include "interface/linker_renewal.hpp"

#include <unordered_map>

#include "core/error.hpp"

namespace sf {

std::vector<int> polygon_nodes(const MeshPositions &m, int p)
{
  const int *loop = m.mesh.polygon_loop(p);
  std::vector<int> nodes(loop, loop + m.mesh.polygon_size(p));
  for (int &v : nodes) v += m.node_offset;
  return nodes;
}

LinkerRenewal::LinkerRenewal(std::vector<int> eligible, int num_fiber_nodes, int target, AssignmentRule rule)
  : eligible_(std::move(eligible)), num_fiber_nodes_(num_fiber_nodes), target_(target), rule_(rule)
{
  if (target < 0) throw InputError("linker target N_LS^tar = " + std::to_string(target) + " is negative");
  for (int node : eligible_)
    if (node < 0 || node >= num_fiber_nodes) throw InputError("eligible linker node " + std::to_string(node) + " is not a fiber node");
}

int LinkerRenewal::follow_topology(const MeshPositions &m, PolygonLinkerTerm &term) const
{
  const VertexMesh &mesh = m.mesh;
  std::unordered_map<std::int64_t, int> index_of_id;
  index_of_id.reserve(mesh.num_polygons());
  for (int p = 0; p < mesh.num_polygons(); ++p) index_of_id.emplace(mesh.polygon_ids[p], p);
  int removed = 0;
  auto &linkers = term.linkers();
  for (int i = static_cast<int>(linkers.size()) - 1; i >= 0; --i) {
    const auto it = index_of_id.find(linkers[i].polygon_id);
    if (it == index_of_id.end() || !mesh.exterior[it->second]) {
      term.remove(i);
      ++removed;
      continue;
    }
    linkers[i].polygon = it->second;
    linkers[i].vertices = polygon_nodes(m, it->second);
  }
  return removed;
}

RenewalCounts LinkerRenewal::renew(const MeshPositions &m, PolygonLinkerTerm &term)
{
  const VertexMesh &mesh = m.mesh;
  RenewalCounts counts;
  auto &linkers = term.linkers();
  for (int i = static_cast<int>(linkers.size()) - 1; i >= 0; --i) {
    const PolygonDefect defect = linkers[i].vertices.size() < 3 ? PolygonDefect::TooFewEdges : polygon_defect(m, linkers[i].polygon, rule_.validity);
    if (defect != PolygonDefect::None) {
      term.remove(i);
      ++counts.invalid;
      ++counts.invalid_by_defect[static_cast<int>(defect)];
    }
  }
  const int wanted = target_ - static_cast<int>(linkers.size());
  if (wanted <= 0) return counts;
  LinkerOccupancy occupancy{std::vector<std::uint8_t>(num_fiber_nodes_, 0), std::vector<std::uint8_t>(mesh.num_polygons(), 0),
                            std::vector<std::uint8_t>(mesh.num_cells(), 0)};
  for (const PolygonLinker &l : linkers) {
    occupancy.node_taken[l.fiber_node] = 1;
    occupancy.polygon_taken[l.polygon] = 1;
    occupancy.cell_taken[mesh.polygon_cells[l.polygon][0]] = 1;
  }
  for (const auto &[node, polygon] : assign_linkers(m, eligible_, wanted, rule_, occupancy)) {
    const int i = term.add(m.box, m.x, node, polygon, polygon_nodes(m, polygon));
    term.linkers()[i].polygon_id = mesh.polygon_ids[polygon];
    ++counts.added;
  }
  return counts;
}

} // namespace sf
