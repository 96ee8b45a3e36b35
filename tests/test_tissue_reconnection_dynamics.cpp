// Standalone spheroid dynamics with reconnections: the energy never rises during the
// overdamped steps between sweeps (solid-like R = 3 spheroid), and a stress test of more than
// 10^4 reconnections on a fluid-like spheroid with a raised threshold, every change validated.
#include <gtest/gtest.h>

#include <iostream>

#include "tissue/reconnection_surface.hpp"
#include "tissue/tissue_dynamics.hpp"
#include "tissue/voronoi_tissue.hpp"

namespace {

using namespace sf;

const Box kBox; // L = 32, the spheroid at the origin

// A prepared spheroid (surface patches merged) after evolve_tissue.
struct SpheroidRun {
  VoronoiTissue tissue;
  std::vector<TissueSample> series;
  TissueDynamicsStats stats;
};

SpheroidRun run_spheroid(double radius, std::uint64_t seed, const TissueDynamicsSpec &spec, Reconnector &reconnector)
{
  SpheroidRun run{build_voronoi_tissue(kBox, {{{0, 0, 0}, radius}}, seed), {}, {}};
  merge_exterior_patches(run.tissue.mesh, run.tissue.positions);
  EXPECT_EQ(evolve_tissue(kBox, spec, run.tissue.mesh, run.tissue.positions, reconnector, nullptr, &run.series, &run.stats), 0);
  return run;
}

long rolled_back(const Reconnector &r)
{
  long n = 0;
  for (const auto &q : r.rejections())
    if (q.reason.find("failed validation") != std::string::npos) n += q.count;
  return n;
}

// Over 5 t0 (1000 steps, 233 reconnections with new elements at 3 x threshold). Not universal:
// steps next to an interior triangle that cannot reconnect (a vertex of it has two edges, see
// docs/design/reconnections.md) raise E_VM by up to 0.03. Over seeds 1-4 and 6-9 of this set-up,
// 3 of 8 runs had such a rise with the vertex model evaluated as three terms and 4 of 8 with the
// fused term (the same physics; rounding differences change the trajectory), seed 4 among the
// latter. Seed 1 has none in either, so a rise here is a new source, not that triangle.
TEST(TissueDynamics, EnergyNeverRisesBetweenReconnections)
{
  TissueDynamicsSpec spec;
  spec.mechanics.s0 = 5.0;
  spec.total_time = 5;
  spec.record_interval = 0.5;
  Reconnector reconnector(spec.reconnection);
  const SpheroidRun run = run_spheroid(3.0, 1, spec, reconnector);
  EXPECT_EQ(run.stats.steps, 1000);
  EXPECT_LE(run.stats.max_energy_increase, 0.0);
  EXPECT_GT(reconnector.counts().i_to_h + reconnector.counts().h_to_i, 200);
  ASSERT_EQ(run.series.size(), 11u);
  EXPECT_LT(run.series.back().energy, run.series.front().energy);
  EXPECT_EQ(run.tissue.mesh.validate(), "");
  EXPECT_EQ(rolled_back(reconnector), 0);
  for (std::size_t i = 1; i < run.series.size(); ++i) {
    EXPECT_NEAR(run.series[i].time, 0.5 * static_cast<double>(i), 1e-12);
    EXPECT_GE(run.series[i].i_to_h, run.series[i - 1].i_to_h);
  }
}

// A raised threshold (0.25, 12.5x the paper's), new elements only 10% above it and a sweep
// after every step make reconnections frequent on a fluid-like spheroid: elements flip back and
// forth (measured for 1.25 t0: 11 548 I->H, 11 499 H->I, 10 808 reversals, no rollback).
TissueDynamicsSpec stress_spec(double total_time, double record_interval)
{
  TissueDynamicsSpec spec;
  spec.mechanics.s0 = 5.8;
  spec.total_time = total_time;
  spec.record_interval = record_interval;
  spec.reconnect_interval = 1;
  spec.reconnection.threshold = 0.25;
  spec.reconnection.new_length_factor = 1.1;
  return spec;
}

TEST(TissueDynamics, StressTenThousandReconnections)
{
  const TissueDynamicsSpec spec = stress_spec(0.75, 0.25);
  Reconnector reconnector(spec.reconnection);
  const SpheroidRun run = run_spheroid(3.0, 5, spec, reconnector);
  const ReconnectionCounts &n = reconnector.counts();
  std::cout << "stress: I->H " << n.i_to_h << ", H->I " << n.h_to_i << ", rejected " << n.rejected << ", reversals " << n.reversals
            << ", neighbour changes " << run.series.back().neighbour_changes << ", sweeps " << run.stats.sweeps << "; copies "
            << reconnector.rollback_copies() << " in " << reconnector.copy_seconds() << " s, validation " << reconnector.validate_seconds()
            << " s, sweeps " << run.stats.sweep_seconds << " s, steps " << run.stats.step_seconds << " s\n";
  for (const auto &r : reconnector.rejections()) std::cout << "  " << r.count << " x " << r.reason << "\n";
  EXPECT_GE(n.i_to_h + n.h_to_i, 10000);
  EXPECT_EQ(rolled_back(reconnector), 0) << "a move produced an invalid mesh";
  EXPECT_EQ(run.tissue.mesh.validate(), "");
  EXPECT_LE(run.stats.max_energy_increase, 0.0);
}

// Each reconnection refreshes the derived arrays locally (VertexMesh::refresh_incidence); after
// every change of the stress test's dynamics they must be those a whole rebuild gives.
TEST(TissueDynamics, RefreshedIncidenceIsTheRebuiltOne)
{
  const TissueDynamicsSpec spec = stress_spec(0.2, 0.2);
  Reconnector reconnector(spec.reconnection);
  long compared = 0;
  reconnector.set_check([&](const VertexMesh &mesh) {
    ++compared;
    VertexMesh rebuilt = mesh;
    rebuilt.build_incidence();
    if (rebuilt.edges != mesh.edges) return std::string("edge list differs from a rebuild");
    if (rebuilt.polygon_edges != mesh.polygon_edges) return std::string("side edges differ from a rebuild");
    if (rebuilt.polygon_cells != mesh.polygon_cells || rebuilt.exterior != mesh.exterior) return std::string("polygon cells differ from a rebuild");
    return std::string();
  });
  const SpheroidRun run = run_spheroid(3.0, 5, spec, reconnector);
  const ReconnectionCounts &n = reconnector.counts();
  EXPECT_GE(n.i_to_h, 1000);
  EXPECT_GE(n.h_to_i, 1000);
  EXPECT_EQ(compared, n.i_to_h + n.h_to_i + n.dissolved); // every change was compared
  EXPECT_EQ(rolled_back(reconnector), 0) << (reconnector.rejections().empty() ? "" : reconnector.rejections().front().example);
  EXPECT_EQ(run.tissue.mesh.validate(), "");
}

} // namespace
