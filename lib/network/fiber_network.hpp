#pragma once
// A fiber network realisation: phantom nodes, bonds and consecutive-bond triplets (the
// angular term's "same fiber" pairs), which nodes are fixed, and the box.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/box.hpp"

namespace sf {

// How a network was made, for the run file: the construction's name, the bonds of the
// undiluted slab lattice and those built (both before any cavity), and the loops cut.
struct ConstructionRecord {
  std::string name = "lammps";
  int lattice_bonds = 0; // 0 when the network was read, not built
  int built_bonds = 0;
  int loops_cut = 0;
  double retained_fraction() const { return lattice_bonds ? static_cast<double>(built_bonds) / lattice_bonds : 0.0; }
};

struct FiberNetwork {
  Box box;
  ConstructionRecord construction;
  double rest_length = 2.0 * 1.4142135623730951; // l_f0 = 2 sqrt(2)
  std::vector<Vec3> position;                    // reference (unsheared) positions
  std::vector<std::uint8_t> fixed;               // 1: node of a fixed layer (z = +-H/2)
  std::vector<std::array<int, 2>> bonds;
  std::vector<std::array<int, 3>> triplets;      // (i, j, k): bonds i-j and j-k, centre j
  // 1 for a surviving node that lost a bond when a cavity was carved (linker eligibility).
  std::vector<std::uint8_t> cavity_boundary;

  int num_nodes() const { return static_cast<int>(position.size()); }
  int num_bonds() const { return static_cast<int>(bonds.size()); }
  // Reference positions as a node-indexed flat array (x0, y0, z0, x1, ...).
  std::vector<double> flat_positions() const;
  // Number of bonds per node.
  std::vector<int> degrees() const;
  // z = 2 N_b / N_n, the paper's mean coordination (all phantom nodes counted).
  double coordination() const { return num_nodes() ? 2.0 * num_bonds() / num_nodes() : 0.0; }
  // Renumbers nodes: node i becomes new_index[i]; bonds and triplets are relabelled and
  // sorted so that element traversal follows node order.
  void renumber(const std::vector<int> &new_index);
  // Removes the nodes with remove[i] != 0 and every bond and triplet touching them; the
  // survivors that lose a bond are marked in cavity_boundary. Returns the new index of each
  // old node (-1 for a removed one).
  std::vector<int> remove_nodes(const std::vector<std::uint8_t> &remove);
};

} // namespace sf
