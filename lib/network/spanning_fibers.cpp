#include "network/spanning_fibers.hpp"

#include <cmath>
#include <map>
#include <utility>

namespace sf {

PlateToPlateLines count_plate_to_plate_lines(const FiberNetwork &net)
{
  // up[(node, s)]: the node one (0, s, 1) step above; a phantom node carries each axis once.
  std::map<std::pair<int, int>, int> up;
  for (const auto &b : net.bonds) {
    const Vec3 d = net.box.delta(net.position[b[0]], net.position[b[1]]);
    if (std::lround(d.x) != 0 || std::lround(d.y) == 0 || std::lround(d.z) == 0) continue;
    const bool rising = d.z > 0;
    const int s = (d.y > 0) == rising ? 1 : -1;
    up[{rising ? b[0] : b[1], s}] = rising ? b[1] : b[0];
  }
  const double half = 0.5 * net.box.H;
  PlateToPlateLines lines;
  for (int i = 0; i < net.num_nodes(); ++i) {
    if (!net.fixed[i] || std::fabs(net.position[i].z + half) > 1e-9) continue;
    for (int s : {1, -1}) {
      int node = i;
      for (auto it = up.find({node, s}); it != up.end(); it = up.find({node, s})) node = it->second;
      if (node != i && std::fabs(net.position[node].z - half) < 1e-9) ++(s > 0 ? lines.stretched : lines.shortened);
    }
  }
  return lines;
}

} // namespace sf
