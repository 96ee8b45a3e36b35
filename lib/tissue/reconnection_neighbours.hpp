#pragma once
// Neighbour bookkeeping for reconnection statistics: the set of cell pairs that share a
// polygon, and the number of pairs gained or lost between two snapshots (a change undone
// inside the window does not count: "distinct neighbour changes").
#include <array>
#include <vector>

#include "tissue/vertex_mesh.hpp"

namespace sf {

// Sorted (c < d) pairs of cells sharing an interior polygon; incidence must be built.
std::vector<std::array<int, 2>> neighbour_pairs(const VertexMesh &mesh);
// Size of the symmetric difference of two sorted pair sets.
long changed_pairs(const std::vector<std::array<int, 2>> &before, const std::vector<std::array<int, 2>> &after);

} // namespace sf
