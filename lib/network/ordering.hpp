#pragma once
// Node orderings for memory locality and factorisation fill.
#include <string>
#include <vector>

#include "network/fiber_network.hpp"

namespace sf {

enum class NodeOrdering { Natural, NestedDissection, Random };

NodeOrdering parse_node_ordering(const std::string &name); // "natural" | "nd" | "random"
const char *node_ordering_name(NodeOrdering o);

// new_index[old] for the chosen ordering: "natural" keeps the construction order (lattice
// sweeps), "nd" is METIS nested dissection of the node graph (bonds and bend triplets),
// "random" is a seeded shuffle (only to measure what locality is worth).
std::vector<int> node_ordering(const FiberNetwork &net, NodeOrdering kind, std::uint64_t seed);

} // namespace sf
