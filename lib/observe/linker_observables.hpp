#pragma once
// Observables of the dynamic linker set at one state (paper, Methods "Mechanical and
// structural observables"): F_L = sqrt(S_L / (3 N_ref)) with S_L the sum of squared linker
// forces on the linked fiber nodes and N_ref = 80 fixed, whatever the instantaneous number.
#include "interface/polygon_linker_term.hpp"

namespace sf {

inline constexpr int kReferenceLinkerCount = 80; // N_LS^ref

struct LinkerObservables {
  int count = 0;
  double energy = 0;
  double force = 0; // F_L
  double length_mean = 0, rest_mean = 0;
};

LinkerObservables measure_linkers(const PolygonLinkerTerm &term, const Box &box, const double *x);

} // namespace sf
