#pragma once
// Standalone spheroid dynamics: overdamped forward-Euler steps on the vertex-model energy
// (K_V, K_A, Gamma, s0, V0 of CellMechanics), a reconnection sweep every `reconnect_interval`
// steps, and the Energy rebuilt only when a sweep changed the topology. A sample is recorded
// at t = 0 and every `record_interval`; neighbour changes are counted per recording window.
#include <petscsys.h>

#include <functional>
#include <memory>
#include <vector>

#include "energy/energy.hpp"
#include "solve/overdamped.hpp"
#include "tissue/cell_observables.hpp"
#include "tissue/reconnection.hpp"

namespace sf {

struct TissueDynamicsSpec {
  CellMechanics mechanics;
  OverdampedSpec overdamped;   // dt = 0.005, mu = 1
  double total_time = 600;     // t0
  double record_interval = 1;  // t0, a multiple of dt
  int reconnect_interval = 10; // steps between sweeps
  ReconnectionSpec reconnection;
};

struct TissueSample {
  double time = 0, energy = 0, mean_shape_index = 0;
  double tension_energy = 0; // the Gamma * (exterior area) part of energy; the rest is the cells' elasticity
  long i_to_h = 0, h_to_i = 0, rejected = 0, reversals = 0, dissolved = 0, neighbour_changes = 0; // cumulative
  int cells = 0, polygons = 0, vertices = 0;
};

struct TissueDynamicsStats {
  long steps = 0, sweeps = 0, rebuilds = 0;
  double max_energy_increase = 0; // largest E_{n+1} - E_n over the overdamped steps
  double step_seconds = 0;        // inside advance_overdamped
  double sweep_seconds = 0;       // reconnection sweeps (detection, moves, validation)
};

// The three vertex-model terms of `mesh` (node offset 0) and an Energy with every vertex free.
std::unique_ptr<Energy> make_tissue_energy(const Box &box, const VertexMesh &mesh, const CellMechanics &mech, std::vector<double> positions);
double mean_shape_index(const Box &box, const VertexMesh &mesh, const std::vector<double> &x);

using TissueSampleCallback = std::function<PetscErrorCode(const TissueSample &)>;

// Evolves mesh and x (3 per vertex) in place; throws InputError for a bad spec.
PetscErrorCode evolve_tissue(const Box &box, const TissueDynamicsSpec &spec, VertexMesh &mesh, std::vector<double> &x,
                             Reconnector &reconnector, const TissueSampleCallback &on_sample, std::vector<TissueSample> *series,
                             TissueDynamicsStats *stats);

} // namespace sf
