#pragma once
// The cells that fill the cavities of a composite scene, one spheroid per placement
// (-spheroid_source; docs/composite.md, "Scene"; docs/tissue.md, "Cut from a relaxed bulk"):
//   voronoi  each spheroid is cut from an unrelaxed Poisson-Voronoi tissue around its centre;
//   bulk     each is cut from its own periodic bulk tissue (side ceil(2R + 4), density 1) after
//            -spheroid_bulk_relax_time of overdamped dynamics with reconnections (no exterior,
//            so Gamma plays no part): the paper's "cut from a bulk confluent tissue".
// Then, in both, each cell's exterior patch is merged into one polygon and the spheroids relax
// on their own (no network) for -spheroid_prerelax_time.
#include <cstdint>
#include <vector>

#include "scene/scene_spec.hpp"
#include "tissue/tissue_dynamics.hpp"
#include "tissue/voronoi_tissue.hpp"

namespace sf {

// cell_seeds stays empty for the bulk source (relaxed cells have no seed). Progress lines of the
// bulk relaxation when `progress`.
VoronoiTissue build_spheroid_tissue(const Box &box, const SpheroidSpec &sph, const std::vector<SpheroidPlacement> &placements,
                                    std::uint64_t seed, bool progress);

// Side of the periodic bulk tissue a spheroid of radius R is cut from.
double bulk_side_for_radius(double radius);

// The overdamped dynamics of sph (mechanics, -pretreat_dt, sweeps) for `time` t0, recorded every
// record_interval: the bulk tissues' and spheroids' relaxations here, spherofiber-spheroid's run.
TissueDynamicsSpec spheroid_dynamics(const SpheroidSpec &sph, double time, double record_interval);

} // namespace sf
