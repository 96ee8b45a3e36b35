#pragma once
// Export and import of a network realisation as a LAMMPS data file (atom_style angle,
// bond_style harmonic, angle_style cosine/squared, units lj, "boundary p p f").
//
// Conventions of the file:
//   * Atoms: "atom-ID molecule-ID atom-type x y z" (molecule 1 for all). Atom type
//     1 = free node, 2 = fixed-layer node, 3 = free cavity-boundary node and, only when such
//     a node exists, 4 = fixed cavity-boundary node, so both flags survive a round trip.
//   * Bond Coeffs (harmonic, E = K (r - r0)^2): K = ks / 2, r0 = rest_length.
//   * Angle Coeffs (cosine/squared, E = K [cos(theta) - cos(theta0)]^2): K = kb / 2,
//     theta0 = 180 degrees. Angle atoms are i j k with centre j, as in FiberNetwork::triplets.
//   * Box: x and y in [-L/2, L/2] (periodic); z in [-L/2, L/2] but non-periodic, and the
//     fixed-layer separation is kept in a header comment "# H = value".
//   * Numbers are written in the shortest form that round-trips a double exactly.
#include <string>
#include <vector>

#include "network/fiber_network.hpp"

namespace sf {

// Fiber stretching and bending moduli in the application's convention
// (E_s = ks/2 (r - r0)^2 per bond, E_b = kb/2 (cos(theta) - cos(180 deg))^2 per triplet).
struct FiberModuli {
  double ks = 10.0;
  double kb = 0.001;
};

// Writes the network to `path` (via path + ".tmp" and a rename, so no half-written file is
// left behind). `positions`, when given, replaces the reference positions (e.g. to export a
// deformed state); it must have one entry per node. Throws InputError naming the path when
// the file cannot be written.
void write_lammps_data(const FiberNetwork &net, const FiberModuli &moduli, const std::string &path,
                       const std::vector<Vec3> *positions = nullptr);

// Reads a file written by write_lammps_data or by LAMMPS's write_data for such a system.
// Atom IDs may come in any order and with gaps; nodes are numbered densely in ID order.
// Image flags in Atoms and the Velocities, Pair Coeffs and PairIJ Coeffs sections are ignored.
// H is taken from the "# H = value" comment if present, else H = L - 2. The moduli from the
// coefficients are returned through `moduli_out` when non-null. Every malformed input throws
// InputError with "path:line: reason".
FiberNetwork read_lammps_data(const std::string &path, FiberModuli *moduli_out = nullptr);

} // namespace sf
