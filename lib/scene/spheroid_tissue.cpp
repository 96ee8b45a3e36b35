#include "scene/spheroid_tissue.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/rng.hpp"
#include "tissue/reconnection_surface.hpp"
#include "tissue/tissue_cut.hpp"
#include "tissue/tissue_dynamics.hpp"

namespace sf {

TissueDynamicsSpec spheroid_dynamics(const SpheroidSpec &sph, double time, double record_interval)
{
  TissueDynamicsSpec dyn;
  dyn.mechanics = sph.mechanics;
  dyn.overdamped = {sph.dt, 1.0};
  dyn.total_time = time;
  dyn.record_interval = record_interval;
  dyn.reconnect_interval = sph.reconnect_interval;
  dyn.reconnection = sph.reconnection;
  return dyn;
}

namespace {
// Overdamped dynamics with reconnections of `mesh` alone; the counters are not carried on.
void relax_alone(const Box &box, const TissueDynamicsSpec &dyn, VertexMesh &mesh, std::vector<double> &x, const TissueSampleCallback &on_sample,
                 const char *what)
{
  Reconnector reconnector(dyn.reconnection);
  std::vector<TissueSample> series;
  TissueDynamicsStats stats;
  if (evolve_tissue(box, dyn, mesh, x, reconnector, on_sample, &series, &stats))
    throw std::runtime_error(std::string(what) + " failed (PETSc error above)");
}

VoronoiTissue cut_from_relaxed_bulk(const SpheroidSpec &sph, const std::vector<SpheroidPlacement> &placements, std::uint64_t seed,
                                    bool progress)
{
  VoronoiTissue t;
  for (std::size_t s = 0; s < placements.size(); ++s) {
    Box bulk_box;
    bulk_box.L = bulk_side_for_radius(placements[s].radius);
    bulk_box.periodic_z = true;
    VoronoiTissue bulk = build_periodic_bulk_tissue(bulk_box, mix64(seed + s));
    if (sph.bulk_relax_time > 0) {
      auto report = [&](const TissueSample &sample) -> PetscErrorCode {
        PetscFunctionBeginUser;
        if (progress)
          PetscCall(PetscPrintf(PETSC_COMM_SELF, "[spheroid %zu] bulk tissue (%d cells, side %g) t %7.2f/%g  E_VM/cell %.6e  mean s %.4f  I->H %ld  H->I %ld\n",
                                s, sample.cells, bulk_box.L, sample.time, sph.bulk_relax_time, sample.energy / sample.cells,
                                sample.mean_shape_index, sample.i_to_h, sample.h_to_i));
        PetscFunctionReturn(0);
      };
      const TissueDynamicsSpec dyn = spheroid_dynamics(sph, sph.bulk_relax_time, std::min(sph.bulk_relax_time, sph.record_interval));
      relax_alone(bulk_box, dyn, bulk.mesh, bulk.positions, report, "the relaxation of a bulk tissue");
    }
    const std::vector<int> kept = append_sphere_cut(bulk_box, bulk.mesh, bulk.positions, {0, 0, 0}, placements[s].radius,
                                                    placements[s].centre, t.mesh, t.positions);
    t.cell_spheroid.insert(t.cell_spheroid.end(), kept.size(), static_cast<int>(s));
  }
  t.mesh.build_incidence();
  if (const std::string error = t.mesh.validate(); !error.empty()) throw std::logic_error("spheroids cut from bulk tissues are invalid: " + error);
  return t;
}
} // namespace

double bulk_side_for_radius(double radius) { return std::max(5.0, std::ceil(2 * radius + 4)); }

VoronoiTissue build_spheroid_tissue(const Box &box, const SpheroidSpec &sph, const std::vector<SpheroidPlacement> &placements,
                                    std::uint64_t seed, bool progress)
{
  VoronoiTissue tissue = sph.source == SpheroidSource::Bulk ? cut_from_relaxed_bulk(sph, placements, seed, progress)
                                                            : build_voronoi_tissue(box, placements, seed);
  merge_exterior_patches(tissue.mesh, tissue.positions);
  if (sph.prerelax_time > 0) relax_alone(box, spheroid_dynamics(sph, sph.prerelax_time, sph.prerelax_time), tissue.mesh, tissue.positions, nullptr, "the pre-relaxation of the spheroids");
  return tissue;
}

} // namespace sf
