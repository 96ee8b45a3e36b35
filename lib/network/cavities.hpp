#pragma once
// Spherical cavities in the fiber network: placement by the paper's rules and carving.
#include <cstdint>
#include <vector>

#include "network/fiber_network.hpp"

namespace sf {

struct Cavity {
  Vec3 centre;
  double radius = 0;
};

// One cavity is centred in the box; several are placed at random with minimum-image centre
// distances > 2R and every centre at least 2R from the fixed layers. packed: count = k^3
// cavities on a cubic grid centred in the box, spacing 2R (1 + 1e-3), the closest these rules
// allow. Throws InputError when the radius cannot fit or no placement is found within the
// attempt budget (or the packed grid breaks a rule).
std::vector<Cavity> place_cavities(const Box &box, int count, double radius, std::uint64_t seed, bool packed = false);

// A bond cut by carving: the surviving node (index after carving) and the lattice site of
// the removed end (where an inclusion node can take its place).
struct CutBond {
  int survivor = -1;
  Vec3 removed_site;
};

struct Carving {
  std::vector<Vec3> removed_sites; // distinct lattice sites of the removed nodes, in node order
  std::vector<CutBond> cut_bonds;  // in bond order
};

// Removes the fiber nodes strictly inside any cavity and all their bonds and triplets.
Carving carve_cavities(FiberNetwork &net, const std::vector<Cavity> &cavities);

// Minimum-image distance from a point to a cavity centre.
double distance_to_centre(const Box &box, Vec3 r, const Cavity &c);
// Whether a point lies strictly inside any of the cavities (what carving removes).
bool inside_a_cavity(const Box &box, Vec3 r, const std::vector<Cavity> &cavities);

} // namespace sf
