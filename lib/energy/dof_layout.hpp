#pragma once
// Which nodes are degrees of freedom: each free node owns one block of 3 entries in the
// PETSc vectors, in node order (nodes are renumbered for locality before the layout).
#include <cstdint>
#include <vector>

namespace sf {

// Consecutive blocks that are consecutive nodes: blocks first_block .. first_block + count - 1 are
// nodes first_node .. first_node + count - 1 (what the copies between a PETSc vector and the
// node-indexed arrays copy in one piece).
struct DofRun {
  int first_block, first_node, count;
};

struct DofLayout {
  std::vector<int> dof_of_node; // block index, or -1 for fixed or unused nodes
  std::vector<int> node_of_dof;
  std::vector<DofRun> runs;     // node_of_dof as runs, in block order
  int num_blocks() const { return static_cast<int>(node_of_dof.size()); }
  int num_dofs() const { return 3 * num_blocks(); }
};

// A node is a DOF unless it is fixed or touches no element (isolated after dilution).
DofLayout make_dof_layout(const std::vector<std::uint8_t> &fixed, const std::vector<std::uint8_t> &used);

} // namespace sf
