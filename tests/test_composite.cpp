// The composite scene and its dynamic linkers: a linker whose polygon a reconnection eliminates
// is dropped and its node reassigned; polygon identities survive index renaming; the composite
// scene carries the vertex-model and linker terms over fiber nodes and vertices while an intact
// scene carries only the fiber terms over free fiber nodes; the initial linkers obey every
// assignment constraint and are force free; the composite Hessian (fiber, vertex-model and
// linker terms, fixed nodes excluded) matches finite differences of the gradient, also after the
// linker set changed and a new matrix took the old one's place.
#include <gtest/gtest.h>

#include <petscmat.h>

#include <cmath>
#include <set>

#include "core/rng.hpp"

#include "interface/linker_renewal.hpp"
#include "reconnection_fixtures.hpp"
#include "scene/spheroid_scene.hpp"
#include "solve/fire.hpp"
#include "solve/relaxer.hpp"
#include "tissue/reconnection_edit.hpp"
#include "term_checks.hpp"

namespace {

using namespace sf;
using namespace sf::test;

// No geometric validity limit: these tests are about topology, not polygon shape.
AssignmentRule permissive_rule(double reach)
{
  AssignmentRule rule;
  rule.max_distance = reach;
  rule.validity = {0.0, 0.0, 1e9, 1.0};
  return rule;
}

// Scene positions: one fiber node (node 0) at `node`, then the mesh vertices.
std::vector<double> with_node(const Vec3 &node, const std::vector<double> &vertices)
{
  std::vector<double> x{node.x, node.y, node.z};
  x.insert(x.end(), vertices.begin(), vertices.end());
  return x;
}

TEST(Composite, LinkerOfAnEliminatedPolygonIsDroppedAndItsNodeReassigned)
{
  // An I->H at an edge ending on the surface creates an exterior triangle; a fiber node just
  // outside it links to it; the H->I that removes the triangle must drop that linker, and the
  // node must then be paired with another polygon.
  Tissue t = prepared_spheroid(3.0, 2);
  const EdgePattern edge = find_edge(t, [](const EdgePattern &p) { return p.cell_a < 0 || p.cell_b < 0; });
  Reconnector reconnector({kThreshold, 1.5});
  shrink(t, {edge.a, edge.b}, 0.5 * kThreshold / distance(t, edge.a, edge.b));
  ASSERT_EQ(reconnector.sweep(kBox, t.mesh, t.x), 1);
  const int triangle = t.mesh.num_polygons() - 1;
  ASSERT_TRUE(t.mesh.exterior[triangle]);
  const std::int64_t triangle_id = t.mesh.polygon_ids[triangle];

  const MeshPositions bare{t.mesh, kBox, t.x.data(), 0};
  const Vec3 centre = polygon_centroid(bare, triangle);
  const Vec3 outward = (1.0 / norm(centre)) * centre; // spheroid centred at the origin
  std::vector<double> x = with_node(centre + 0.05 * outward, t.x);
  LinkerRenewal renewal({0}, 1, 1, permissive_rule(3.0));
  PolygonLinkerTerm term(1.0);
  RenewalCounts counts = renewal.renew({t.mesh, kBox, x.data(), 1}, term);
  ASSERT_EQ(counts.added, 1);
  ASSERT_EQ(term.linkers()[0].polygon, triangle);
  EXPECT_EQ(term.linkers()[0].polygon_id, triangle_id);

  const int *tri = t.mesh.polygon_loop(triangle);
  shrink(t, {tri[0], tri[1], tri[2]}, 1.0 / 3.0);
  ASSERT_EQ(reconnector.sweep(kBox, t.mesh, t.x), 1);
  ASSERT_EQ(reconnector.counts().h_to_i, 1);
  for (std::int64_t id : t.mesh.polygon_ids) ASSERT_NE(id, triangle_id) << "the triangle's identity outlived it";

  x = with_node(centre + 0.05 * outward, t.x);
  const MeshPositions after{t.mesh, kBox, x.data(), 1};
  EXPECT_EQ(renewal.follow_topology(after, term), 1);
  EXPECT_TRUE(term.linkers().empty());
  counts = renewal.renew(after, term);
  ASSERT_EQ(counts.added, 1) << "the released node is paired again";
  const PolygonLinker &l = term.linkers()[0];
  EXPECT_EQ(l.fiber_node, 0);
  EXPECT_TRUE(t.mesh.exterior[l.polygon]);
  EXPECT_NE(l.polygon_id, triangle_id);
  EXPECT_NEAR(term.energy(kBox, x.data()), 0.0, 1e-15) << "a new linker is force free";
}

TEST(Composite, LinkersFollowARenamedPolygon)
{
  // Removing a polygon moves the last one into its slot: a linker on the last polygon must
  // follow it to its new index with the same loop, and keep its rest length.
  // (The mesh is no longer closed after these removals; the bookkeeping is what is tested.)
  Tissue t = prepared_spheroid(3.0, 2);
  while (!t.mesh.exterior[t.mesh.num_polygons() - 1]) {
    remove_polygon(t.mesh, t.mesh.num_polygons() - 1);
    t.mesh.build_incidence();
  }
  const int last = t.mesh.num_polygons() - 1;
  int removed = -1;
  for (int p = 0; p < last && removed < 0; ++p)
    if (!t.mesh.exterior[p]) removed = p;
  const std::vector<int> loop(t.mesh.polygon_loop(last), t.mesh.polygon_loop(last) + t.mesh.polygon_size(last));
  std::vector<double> x = with_node({0, 0, 10}, t.x);
  PolygonLinkerTerm term(1.0);
  std::vector<int> nodes = loop;
  for (int &v : nodes) v += 1;
  term.add(kBox, x.data(), 0, last, nodes);
  term.linkers()[0].polygon_id = t.mesh.polygon_ids[last];
  term.linkers()[0].rest_length = 0.25;

  remove_polygon(t.mesh, removed);
  t.mesh.build_incidence();
  LinkerRenewal renewal({0}, 1, 1, permissive_rule(2.0));
  EXPECT_EQ(renewal.follow_topology({t.mesh, kBox, x.data(), 1}, term), 0);
  ASSERT_EQ(term.linkers().size(), 1u);
  EXPECT_EQ(term.linkers()[0].polygon, removed);
  EXPECT_EQ(term.linkers()[0].vertices, nodes);
  EXPECT_EQ(term.linkers()[0].rest_length, 0.25);
}

SceneSpec small_spec(bool spheroids)
{
  SceneSpec spec;
  spec.network.L = 20;
  spec.cavities = {1, 3.0};
  if (!spheroids) spec.cavities.count = 0;
  spec.spheroids.enabled = spheroids;
  spec.spheroids.prerelax_time = 0;
  return spec;
}

std::set<std::string> term_names(const Energy &e)
{
  std::set<std::string> names;
  for (const auto &t : e.terms()) names.emplace(t->name());
  return names;
}

TEST(Composite, ScenesCarryOnlyWhatTheyNeed)
{
  const FiberScene intact = build_fiber_scene(small_spec(false), 4);
  EXPECT_EQ(term_names(*intact.energy), (std::set<std::string>{"Fiber"}));
  EXPECT_EQ(intact.num_nodes(), intact.network.num_nodes()) << "no inclusion or vertex nodes";
  int free_used = 0;
  std::vector<std::uint8_t> used(intact.network.num_nodes(), 0);
  for (const auto &b : intact.network.bonds) used[b[0]] = used[b[1]] = 1;
  for (int i = 0; i < intact.network.num_nodes(); ++i) free_used += used[i] && !intact.network.fixed[i];
  EXPECT_EQ(intact.energy->layout().num_blocks(), free_used) << "the DOF vector holds only the free fiber nodes";
  EXPECT_EQ(intact.energy->positions().size(), 3u * intact.network.num_nodes());

  const SpheroidScene composite = build_spheroid_scene(small_spec(true), 4);
  EXPECT_EQ(term_names(composite.energy()),
            (std::set<std::string>{"Fiber", "VertexModel", "Linker"}));
  EXPECT_EQ(composite.energy().positions().size(), 3u * (composite.vertex_offset() + composite.mesh.num_vertices));
  int free_fiber = 0;
  for (int node : composite.energy().layout().node_of_dof) free_fiber += node < composite.vertex_offset();
  EXPECT_EQ(composite.energy().layout().num_blocks(), free_fiber + composite.mesh.num_vertices) << "every vertex is free";
}

// Whether the relaxer's FIRE uses the per-node power test.
PetscErrorCode fire_power_test_is_local(Energy &energy, const RelaxSpec &relax, bool *local)
{
  PetscBool on;
  PetscFunctionBeginUser;
  Relaxer relaxer(energy, relax);
  PetscCall(relaxer.setup());
  PetscCall(TaoFireGetLocalPower(relaxer.tao(), &on));
  *local = on;
  PetscFunctionReturn(0);
}

// -relax_fire_local_power (a scene option) sets the default of FIRE's power test;
// -tao_fire_local_power overrides it.
TEST(Composite, SceneOptionSetsTheDefaultOfFiresPowerTest)
{
  SceneSpec parsed;
  ASSERT_EQ(PetscOptionsInsertString(nullptr, "-relax_fire_local_power"), 0);
  ASSERT_EQ(parse_scene_spec(PETSC_COMM_SELF, &parsed), 0);
  ASSERT_EQ(PetscOptionsClear(nullptr), 0);
  EXPECT_TRUE(parsed.relax.fire_local_power);

  FiberScene scene = build_fiber_scene(small_spec(false), 4);
  RelaxSpec relax = small_spec(false).relax;
  bool local = true;
  ASSERT_EQ(fire_power_test_is_local(*scene.energy, relax, &local), 0);
  EXPECT_FALSE(local) << "the literal FIRE 2.0 by default";
  relax.fire_local_power = true;
  ASSERT_EQ(fire_power_test_is_local(*scene.energy, relax, &local), 0);
  EXPECT_TRUE(local);
  ASSERT_EQ(PetscOptionsInsertString(nullptr, "-tao_fire_local_power 0"), 0);
  ASSERT_EQ(fire_power_test_is_local(*scene.energy, relax, &local), 0);
  ASSERT_EQ(PetscOptionsClear(nullptr), 0);
  EXPECT_FALSE(local) << "the TAO option overrides the scene's default";
}

TEST(Composite, InitialLinkersObeyTheAssignmentRules)
{
  const SpheroidScene s = build_spheroid_scene(small_spec(true), 4);
  EXPECT_EQ(s.renewal->target(), 32) << "round(80 * 3^2 / 4.77^2)";
  const auto &linkers = s.linkers->linkers();
  ASSERT_GT(linkers.size(), 0u);
  EXPECT_LE(static_cast<int>(linkers.size()), s.renewal->target());
  const MeshPositions m = s.mesh_positions();
  const std::set<int> eligible(s.renewal->eligible().begin(), s.renewal->eligible().end());
  std::set<int> nodes, polygons, cells;
  for (std::size_t i = 0; i < linkers.size(); ++i) {
    const PolygonLinker &l = linkers[i];
    EXPECT_TRUE(eligible.count(l.fiber_node)) << "linker " << i << " starts at a node that is not on a cavity boundary";
    EXPECT_TRUE(nodes.insert(l.fiber_node).second) << "two linkers on fiber node " << l.fiber_node;
    EXPECT_TRUE(polygons.insert(l.polygon).second) << "two linkers on polygon " << l.polygon;
    EXPECT_TRUE(cells.insert(s.mesh.polygon_cells[l.polygon][0]).second) << "two linkers on one boundary cell";
    EXPECT_TRUE(s.mesh.exterior[l.polygon]);
    EXPECT_EQ(polygon_defect(m, l.polygon, s.renewal->rule().validity), PolygonDefect::None);
    EXPECT_LE(s.linkers->length(s.fibers.network.box, m.x, static_cast<int>(i)), 2.0);
    EXPECT_EQ(l.polygon_id, s.mesh.polygon_ids[l.polygon]);
  }
  EXPECT_NEAR(s.linkers->energy(s.fibers.network.box, m.x), 0.0, 1e-14) << "new linkers are force free";
}

// Central differences along a random direction: the error falls as h^2 (1.6e-4, 1.6e-6, 1.6e-8
// for h = 1e-5, 1e-6, 1e-7: the short reconnection-scale edges have large third derivatives); a
// wrong block would leave an O(1e-2) error.
PetscErrorCode directional_hessian_error(Energy &energy, Mat H, double *error)
{
  return test::directional_hessian_error(energy, H, 1e-7, error);
}

TEST(Composite, HessianMatchesFiniteDifferencesAlsoAfterTheLinkersChange)
{
  SpheroidScene s = build_spheroid_scene(small_spec(true), 4);
  for (auto &l : s.linkers->linkers()) l.rest_length *= 0.5; // loaded linkers
  Mat H;
  double error = 1;
  ASSERT_EQ(s.energy().create_hessian(&H), 0);
  ASSERT_EQ(directional_hessian_error(s.energy(), H, &error), 0);
  EXPECT_LT(error, 1e-6) << error;
  ASSERT_EQ(MatDestroy(&H), 0);

  // Drop half of the linkers and assemble into a new matrix (often at the freed one's address).
  const std::size_t before = s.linkers->linkers().size();
  for (std::size_t i = 0; i < before / 2; ++i) s.linkers->remove(0);
  ASSERT_EQ(s.energy().create_hessian(&H), 0);
  ASSERT_EQ(directional_hessian_error(s.energy(), H, &error), 0);
  EXPECT_LT(error, 1e-6) << error;
  ASSERT_EQ(MatDestroy(&H), 0);
}

} // namespace
