#include "scene/spheroid_scene.hpp"

#include <algorithm>

#include "core/rng.hpp"
#include "scene/spheroid_tissue.hpp"
#include "tissue/vertex_terms.hpp"

namespace sf {

namespace {
// The Energy over fiber nodes and vertices, keeping the fiber and linker terms of `previous`.
std::unique_ptr<Energy> composite_energy(SpheroidScene &scene, std::vector<std::unique_ptr<Term>> kept, std::vector<double> x)
{
  const int offset = scene.vertex_offset(), nv = scene.mesh.num_vertices;
  std::vector<std::unique_ptr<Term>> terms;
  for (auto &t : kept)
    if (t->group() != TermGroup::VertexModel) terms.push_back(std::move(t));
  append_vertex_model_terms(terms, scene.mesh, offset, scene.mechanics);
  std::vector<std::uint8_t> fixed(scene.fibers.network.fixed), used(scene.fiber_used);
  fixed.resize(offset + nv, 0);
  used.resize(offset + nv, 1);
  return std::make_unique<Energy>(scene.fibers.network.box, std::move(terms), make_dof_layout(fixed, used), std::move(x));
}

// Eligible: free fiber nodes that lost a bond when the cavities were carved and still have one.
std::vector<int> eligible_nodes(const FiberNetwork &net, const std::vector<std::uint8_t> &used)
{
  std::vector<int> nodes;
  for (int i = 0; i < net.num_nodes(); ++i)
    if (net.cavity_boundary[i] && used[i] && !net.fixed[i]) nodes.push_back(i);
  return nodes;
}
} // namespace

std::vector<double> SpheroidScene::vertex_positions() const
{
  const std::vector<double> &x = energy().positions();
  return std::vector<double>(x.begin() + 3 * vertex_offset(), x.end());
}

int SpheroidScene::replace_tissue(VertexMesh new_mesh, const std::vector<double> &vertex_x)
{
  mesh = std::move(new_mesh);
  std::vector<double> x = std::move(energy().positions());
  x.resize(3 * vertex_offset());
  x.insert(x.end(), vertex_x.begin(), vertex_x.end());
  fibers.energy = composite_energy(*this, fibers.energy->release_terms(), std::move(x));
  return renewal->follow_topology(mesh_positions(), *linkers);
}

double SpheroidScene::vertex_model_energy() const { return energy().group_energy(TermGroup::VertexModel); }

SpheroidScene build_spheroid_scene(const SceneSpec &spec, std::uint64_t seed, bool placeholder_tissue)
{
  auto [net, cavities, carving] = build_carved_network(spec, seed);
  SpheroidScene scene;
  scene.fiber_used.assign(net.num_nodes(), 0);
  for (const auto &b : net.bonds) scene.fiber_used[b[0]] = scene.fiber_used[b[1]] = 1;
  const std::vector<int> eligible = eligible_nodes(net, scene.fiber_used);
  scene.fibers = make_fiber_scene(std::move(net), spec.network.ks, spec.network.kb);
  scene.fibers.cavities = cavities;
  scene.mechanics = spec.spheroids.mechanics;

  std::vector<SpheroidPlacement> placements;
  std::vector<double> radii;
  for (const Cavity &c : cavities) {
    placements.push_back({c.centre, c.radius});
    radii.push_back(c.radius);
  }
  SpheroidSpec source = spec.spheroids;
  if (placeholder_tissue) source.bulk_relax_time = source.prerelax_time = 0;
  VoronoiTissue tissue = build_spheroid_tissue(scene.fibers.network.box, source, placements,
                                               mix64(seed ^ static_cast<std::uint64_t>(Stream::Tissue)), spec.progress);
  scene.mesh = std::move(tissue.mesh);

  auto linkers = std::make_unique<PolygonLinkerTerm>(spec.linkers.k);
  scene.linkers = linkers.get();
  std::vector<std::unique_ptr<Term>> terms = scene.fibers.energy->release_terms();
  terms.push_back(std::move(linkers));
  std::vector<double> x = std::move(scene.fibers.energy->positions());
  x.insert(x.end(), tissue.positions.begin(), tissue.positions.end());
  scene.fibers.energy = composite_energy(scene, std::move(terms), std::move(x));

  const SpheroidSpec &sph = spec.spheroids;
  AssignmentRule rule;
  rule.max_distance = sph.linker_reach;
  const int target = sph.linker_target > 0 ? sph.linker_target : target_linker_count(radii);
  scene.renewal = std::make_unique<LinkerRenewal>(eligible, scene.vertex_offset(), target, rule);
  scene.renewal->renew(scene.mesh_positions(), *scene.linkers);
  return scene;
}

} // namespace sf
