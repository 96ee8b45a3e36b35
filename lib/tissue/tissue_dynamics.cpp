#include "tissue/tissue_dynamics.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/error.hpp"
#include "solve/step_schedule.hpp"
#include "tissue/mesh_geometry.hpp"
#include "tissue/reconnection_neighbours.hpp"
#include "tissue/vertex_terms.hpp"

namespace sf {

namespace {

long whole_steps(double time, double dt, const char *what)
{
  const double steps = time / dt;
  if (!(steps >= 1) || std::abs(steps - std::round(steps)) > 1e-6 * steps)
    throw InputError(std::string(what) + " = " + std::to_string(time) + " must be a positive multiple of dt = " + std::to_string(dt));
  return std::lround(steps);
}

} // namespace

std::unique_ptr<Energy> make_tissue_energy(const Box &box, const VertexMesh &mesh, const CellMechanics &mech, std::vector<double> positions)
{
  std::vector<std::unique_ptr<Term>> terms;
  append_vertex_model_terms(terms, mesh, 0, mech);
  const std::vector<std::uint8_t> fixed(mesh.num_vertices, 0), used(mesh.num_vertices, 1);
  return std::make_unique<Energy>(box, std::move(terms), make_dof_layout(fixed, used), std::move(positions));
}

double mean_shape_index(const Box &box, const VertexMesh &mesh, const std::vector<double> &x)
{
  const MeshPositions m{mesh, box, x.data()};
  double sum = 0;
  for (int c = 0; c < mesh.num_cells(); ++c) sum += shape_index(cell_area(m, c), cell_volume(m, c));
  return sum / mesh.num_cells();
}

PetscErrorCode evolve_tissue(const Box &box, const TissueDynamicsSpec &spec, VertexMesh &mesh, std::vector<double> &x,
                             Reconnector &reconnector, const TissueSampleCallback &on_sample, std::vector<TissueSample> *series,
                             TissueDynamicsStats *stats)
{
  const long total = whole_steps(spec.total_time, spec.overdamped.dt, "total time");
  const long record = whole_steps(spec.record_interval, spec.overdamped.dt, "record interval");
  if (spec.reconnect_interval < 1) throw InputError("reconnect interval must be at least 1 step");
  PetscFunctionBeginUser;
  *stats = {};
  std::unique_ptr<Energy> energy = make_tissue_energy(box, mesh, spec.mechanics, std::move(x));
  std::vector<std::array<int, 2>> window_start = neighbour_pairs(mesh);
  long neighbour_changes = 0;
  auto sample = [&](long step) -> PetscErrorCode {
    PetscFunctionBeginUser;
    const std::vector<std::array<int, 2>> now = neighbour_pairs(mesh);
    neighbour_changes += changed_pairs(window_start, now);
    window_start = now;
    const ReconnectionCounts &n = reconnector.counts();
    TissueSample s{step * spec.overdamped.dt, energy->group_energy(TermGroup::VertexModel), mean_shape_index(box, mesh, energy->positions()),
                   energy->term_energy("BoundaryTension"), n.i_to_h, n.h_to_i, n.rejected, n.reversals, n.dissolved, neighbour_changes, mesh.num_cells(), mesh.num_polygons(), mesh.num_vertices};
    series->push_back(s);
    if (on_sample) PetscCall(on_sample(s));
    PetscFunctionReturn(0);
  };
  PetscCall(sample(0));
  auto advance = [&](long step, long chunk) -> PetscErrorCode {
    PetscFunctionBeginUser;
    OverdampedStats od;
    energy->set_context("overdamped tissue dynamics, steps from t = " + std::to_string(step * spec.overdamped.dt));
    PetscCall(advance_overdamped(*energy, spec.overdamped, chunk, &od));
    stats->max_energy_increase = std::max(stats->max_energy_increase, od.max_increase);
    stats->step_seconds += od.seconds;
    stats->steps = step + chunk;
    PetscFunctionReturn(0);
  };
  auto sweep = [&](long) -> PetscErrorCode {
    const auto start = std::chrono::steady_clock::now();
    ++stats->sweeps;
    if (reconnector.sweep(box, mesh, energy->positions()) > 0) {
      energy = make_tissue_energy(box, mesh, spec.mechanics, std::move(energy->positions()));
      ++stats->rebuilds;
    }
    stats->sweep_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return 0;
  };
  PetscCall(run_step_schedule({total, spec.reconnect_interval, record}, 0, advance, sweep, sample));
  x = std::move(energy->positions());
  PetscFunctionReturn(0);
}

} // namespace sf
