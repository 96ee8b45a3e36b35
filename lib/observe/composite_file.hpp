#pragma once
// What a composite run adds to its realisation file (observe/run_file.hpp): the stage
// columns, the pretreatment series, the tissue topology, the linkers and the counters, so that
// a killed run resumes from its own output. Layout in docs/design/composite.md.
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "tissue/reconnection.hpp"
#include "tissue/vertex_mesh.hpp"

namespace sf {

namespace h5 {
class File;
}

// One row per relaxed state (parallel to RunRecord::steps).
struct CompositeRow {
  double e_vm = 0, e_linker = 0;
  double linker_force = 0;                       // F_L
  double linker_length_mean = 0, linker_rest_mean = 0;
  double activity = 0;                           // A_L = new assignments / logged intervals
  double chi = 0;                                // chi_L = N_new(0, gamma) / N_LS(0)
  std::int64_t linkers = 0, target = 0;
  std::int64_t new_assignments = 0;              // in this stage
  std::int64_t vanished = 0, invalid = 0;        // linkers removed in this stage: polygon gone / invalid
  std::int64_t intervals = 0;                    // logged intervals M_k (per check interval)
  std::int64_t cumulative_new = 0;               // N_new(0, gamma): shear stages only
  std::int64_t reconnections = 0, restarts = 0;  // in this stage; restarts: solves resumed after one
  std::int64_t contraction_updates = 0;
};

struct PretreatSample {
  double time = 0, e_vm = 0, e_fb = 0, e_linker = 0;
  std::int64_t linkers = 0, new_assignments = 0, i_to_h = 0, h_to_i = 0, cells = 0, vertices = 0;
};

struct SavedLinker {
  std::int64_t fiber_node = -1, polygon_id = -1;
  double rest_length = 0;
};

// The tissue and linkers of a snapshot (the positions are in RunRecord::snapshots).
struct TissueSnapshot {
  std::int64_t step = 0;
  VertexMesh mesh;
  std::vector<std::int64_t> linker_nodes, linker_polygons; // fiber node and polygon index of each linker
};

// The state at the end of the pretreatment, kept so that other runs (active and passive
// linkers, the prestress and contraction scans) can start from it (-pretreated_from).
struct PretreatedState {
  std::vector<double> positions; // all nodes
  VertexMesh mesh;
  std::vector<SavedLinker> linkers;
  ReconnectionCounts reconnections;
};

// Per-cell observables of the recorded gamma = 0 state (cells of all spheroids, in mesh order):
// the layer from the surface, the maximum shear stress and the shape anisotropy (paper, Fig. S5).
struct CellsAtZero {
  std::vector<std::int64_t> layer;
  std::vector<double> volume, shape_index, pressure, tau_max, anisotropy;
};

struct CompositeRecord {
  std::vector<CompositeRow> rows;
  std::vector<PretreatSample> pretreatment;
  std::int64_t pretreat_steps = 0; // overdamped steps done
  double pretreat_step_seconds = 0;  // inside the forward-Euler steps
  double pretreat_sweep_seconds = 0; // reconnection sweeps, energy rebuilds and linker checks
  double prerelax_seconds = 0;       // scene set-up including the spheroids' pre-relaxation
  std::int64_t linkers_at_zero = 0; // N_LS(0), at the recorded gamma = 0 state
  CellsAtZero cells_at_zero;
  VertexMesh mesh;                 // topology (incidence rebuilt on reading)
  std::vector<SavedLinker> linkers;
  ReconnectionCounts reconnections;
  std::vector<TissueSnapshot> snapshots;
  std::optional<PretreatedState> pretreated;
};

void write_composite(h5::File &f, const CompositeRecord &record);
CompositeRecord read_composite(const h5::File &f); // throws std::runtime_error

} // namespace sf
