#pragma once
// Fixed-topology spring-network inclusion of the toy control (paper, Methods
// "Fixed-topology spring-network control"): one non-phantom node per FCC lattice site inside
// the cavity, nearest-neighbour springs only. Rigid keeps every nearest-neighbour bond
// (z_I ~ 8.3 for R = 6); floppy removes bonds at random down to a target z_I (4.0).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/box.hpp"

namespace sf {

enum class InclusionType { None, Floppy, Rigid };

InclusionType parse_inclusion_type(const std::string &name); // "none" | "floppy" | "rigid"
const char *inclusion_type_name(InclusionType type);

struct InclusionParams {
  InclusionType type = InclusionType::None;
  double floppy_z = 4.0;    // target z_I = 2 N_b / N_n of the floppy inclusion
  int min_degree = 3;       // floppy dilution never leaves a node with fewer bonds
  double bond_length = 2.0 * 1.4142135623730951; // FCC nearest-neighbour distance, = l_I0
};

struct SpringInclusion {
  std::vector<Vec3> sites;                // node positions (initially force free)
  std::vector<std::array<int, 2>> bonds;  // local node indices, i < j
  double bond_length = 0;                 // rest length l_I0 of every bond (= lattice spacing)
  int num_nodes() const { return static_cast<int>(sites.size()); }
  double coordination() const { return sites.empty() ? 0.0 : 2.0 * bonds.size() / sites.size(); }
};

// Builds the inclusion on the given lattice sites. The floppy dilution is seeded (stream
// Inclusion) and visits bonds in random order, skipping a bond whose removal would leave an
// end with fewer than min_degree bonds; InputError if the target z_I cannot be reached.
SpringInclusion build_spring_inclusion(const Box &box, const std::vector<Vec3> &sites, const InclusionParams &params,
                                       std::uint64_t seed);

} // namespace sf
