#pragma once
// Linker endpoints of the toy control: linkers take the place of fiber bonds cut by the
// cavity, joining the surviving fiber node to the inclusion node on the removed site.
#include <array>
#include <cstdint>
#include <vector>

#include "network/cavities.hpp"

namespace sf {

// Picks `count` cut bonds at random (stream Linkers), at most one linker per fiber node, and
// returns (fiber node, site index in `sites`) pairs. The choice depends only on the network,
// the cavity and the seed, so floppy and rigid inclusions get the same endpoints.
// InputError when fewer than `count` distinct fiber nodes are available.
std::vector<std::array<int, 2>> choose_permanent_linkers(const std::vector<CutBond> &cut, const std::vector<Vec3> &sites,
                                                         int count, std::uint64_t seed);

} // namespace sf
