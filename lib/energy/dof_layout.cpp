#include "energy/dof_layout.hpp"

namespace sf {

DofLayout make_dof_layout(const std::vector<std::uint8_t> &fixed, const std::vector<std::uint8_t> &used)
{
  DofLayout layout;
  layout.dof_of_node.assign(fixed.size(), -1);
  for (std::size_t i = 0; i < fixed.size(); ++i)
    if (!fixed[i] && used[i]) {
      layout.dof_of_node[i] = layout.num_blocks();
      layout.node_of_dof.push_back(static_cast<int>(i));
    }
  return layout;
}

} // namespace sf
