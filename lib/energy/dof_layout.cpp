#include "energy/dof_layout.hpp"

namespace sf {

DofLayout make_dof_layout(const std::vector<std::uint8_t> &fixed, const std::vector<std::uint8_t> &used)
{
  DofLayout layout;
  layout.dof_of_node.assign(fixed.size(), -1);
  for (std::size_t i = 0; i < fixed.size(); ++i)
    if (!fixed[i] && used[i]) {
      const int block = layout.num_blocks(), node = static_cast<int>(i);
      layout.dof_of_node[i] = block;
      layout.node_of_dof.push_back(node);
      if (!layout.runs.empty() && layout.runs.back().first_node + layout.runs.back().count == node) ++layout.runs.back().count;
      else layout.runs.push_back({block, node, 1});
    }
  return layout;
}

} // namespace sf
