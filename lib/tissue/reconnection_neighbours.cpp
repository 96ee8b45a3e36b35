#include "tissue/reconnection_neighbours.hpp"

#include <algorithm>
#include <iterator>

namespace sf {

std::vector<std::array<int, 2>> neighbour_pairs(const VertexMesh &mesh)
{
  std::vector<std::array<int, 2>> pairs;
  for (int p = 0; p < mesh.num_polygons(); ++p) {
    if (mesh.exterior[p]) continue;
    const auto c = mesh.polygon_cells[p];
    pairs.push_back({std::min(c[0], c[1]), std::max(c[0], c[1])});
  }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  return pairs;
}

long changed_pairs(const std::vector<std::array<int, 2>> &before, const std::vector<std::array<int, 2>> &after)
{
  std::vector<std::array<int, 2>> difference;
  std::set_symmetric_difference(before.begin(), before.end(), after.begin(), after.end(), std::back_inserter(difference));
  return static_cast<long>(difference.size());
}

} // namespace sf
