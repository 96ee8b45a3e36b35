#pragma once
// Pairing of eligible fiber nodes with exterior polygons (paper, Methods "Dynamic
// spheroid-fiber linkers"): each free eligible node proposes its nearest available valid
// exterior polygon within max_distance (centroid distance, minimum image); proposals are
// accepted in order of separation with at most one linker per fiber node, per polygon and per
// boundary cell, until the target is reached. *Decision*: nodes whose proposal lost propose
// again (next nearest available polygon) in further rounds, until a round accepts nothing,
// which is how "the pairing routine attempts to restore N_tar from the remaining eligible
// nodes and valid polygons" is read. Ties are broken by node, then polygon index.
#include <array>
#include <cstdint>
#include <vector>

#include "interface/polygon_validity.hpp"

namespace sf {

struct AssignmentRule {
  double max_distance = 2.0;
  PolygonValidityRule validity;
};

struct LinkerOccupancy {
  std::vector<std::uint8_t> node_taken;    // per scene node
  std::vector<std::uint8_t> polygon_taken; // per mesh polygon
  std::vector<std::uint8_t> cell_taken;    // per mesh cell
};

// Accepts up to `wanted` new (fiber node, polygon) pairs, in acceptance order, marking them in
// `occupancy`. `eligible` lists the candidate fiber nodes (scene indices); the mesh's vertex v
// is scene node m.node_offset + v.
std::vector<std::array<int, 2>> assign_linkers(const MeshPositions &m, const std::vector<int> &eligible, int wanted,
                                               const AssignmentRule &rule, LinkerOccupancy &occupancy);

// N_LS^tar = round(80 * total nominal surface area / (4 pi 4.77^2)): 80 linkers for one
// R = 4.77 spheroid, the same surface density for other radii and numbers.
int target_linker_count(const std::vector<double> &radii);

} // namespace sf
