#include "scene/fiber_scene.hpp"

#include "interface/permanent_linkers.hpp"
#include "network/fcc_builder.hpp"
#include "network/lammps_io.hpp"
#include "network/ordering.hpp"

namespace sf {

std::vector<double> FiberScene::reference_positions() const
{
  std::vector<double> x = network.flat_positions();
  for (const Vec3 &r : inclusion.sites) x.insert(x.end(), {r.x, r.y, r.z});
  return x;
}

namespace {
std::vector<std::array<int, 2>> offset_pairs(std::vector<std::array<int, 2>> pairs, int first, int second)
{
  for (auto &p : pairs) p = {p[0] + first, p[1] + second};
  return pairs;
}
} // namespace

FiberScene make_fiber_scene(FiberNetwork network, double ks, double kb, Attachments attachments)
{
  FiberScene scene;
  scene.network = std::move(network);
  scene.inclusion = std::move(attachments.inclusion);
  const FiberNetwork &net = scene.network;
  const int offset = scene.first_inclusion_node();
  std::vector<double> x = scene.reference_positions();

  std::vector<std::uint8_t> used(scene.num_nodes(), 0), fixed(net.fixed);
  fixed.resize(scene.num_nodes(), 0);
  auto mark_used = [&](const std::vector<std::array<int, 2>> &pairs) {
    for (const auto &p : pairs) used[p[0]] = used[p[1]] = 1;
  };
  std::vector<std::unique_ptr<Term>> terms;
  auto fiber = std::make_unique<FiberTerm>(net.bonds, net.triplets, ks, net.rest_length, kb);
  mark_used(net.bonds);
  scene.fiber = fiber.get();
  scene.stretch = &fiber->stretch();
  scene.bend = &fiber->bend();
  terms.push_back(std::move(fiber));
  if (scene.inclusion.num_nodes() > 0) {
    auto bonds = offset_pairs(scene.inclusion.bonds, offset, offset);
    mark_used(bonds);
    auto springs = std::make_unique<SpringTerm>("InclusionSpring", TermGroup::Inclusion, std::move(bonds), attachments.inclusion_k,
                                                std::vector<double>(scene.inclusion.bonds.size(), scene.inclusion.bond_length));
    scene.inclusion_springs = springs.get();
    terms.push_back(std::move(springs));
  }
  if (!attachments.linkers.empty()) {
    auto pairs = offset_pairs(attachments.linkers, 0, offset);
    mark_used(pairs);
    auto linkers = std::make_unique<SpringTerm>("Linker", TermGroup::Linker, pairs, attachments.linker_k,
                                                std::vector<double>(pairs.size(), 0.0));
    linkers->lengths(net.box, x.data(), linkers->rest_lengths().data()); // force free at the start
    scene.linkers = linkers.get();
    terms.push_back(std::move(linkers));
  }
  scene.energy = std::make_unique<Energy>(net.box, std::move(terms), make_dof_layout(fixed, used), std::move(x));
  return scene;
}

CarvedNetwork build_carved_network(const SceneSpec &spec, std::uint64_t seed)
{
  CarvedNetwork c;
  if (spec.network.read_lammps.empty()) {
    // Cavity placement depends on the box and the seed only, so it may come first.
    const Box box{spec.network.L, spec.network.L - 2.0};
    c.cavities = place_cavities(box, spec.cavities.count, spec.cavities.radius, seed, spec.cavities.packed);
    FccParams params{spec.network.L, spec.network.p, seed, spec.network.construction, {}};
    if (spec.network.loop_cut_cavities_first) params.hole = [&](Vec3 r) { return inside_a_cavity(box, r, c.cavities); };
    c.network = build_fcc_network(params);
  } else {
    c.network = read_lammps_data(spec.network.read_lammps);
    c.cavities = place_cavities(c.network.box, spec.cavities.count, spec.cavities.radius, seed, spec.cavities.packed);
  }
  c.carving = carve_cavities(c.network, c.cavities);
  const std::vector<int> order = node_ordering(c.network, parse_node_ordering(spec.network.ordering), seed);
  c.network.renumber(order);
  for (auto &cut : c.carving.cut_bonds) cut.survivor = order[cut.survivor];
  return c;
}

FiberScene build_fiber_scene(const SceneSpec &spec, std::uint64_t seed)
{
  auto [net, cavities, carving] = build_carved_network(spec, seed);

  Attachments attachments;
  const InclusionParams params{parse_inclusion_type(spec.inclusion.type), spec.inclusion.floppy_z};
  if (params.type != InclusionType::None) {
    attachments.inclusion = build_spring_inclusion(net.box, carving.removed_sites, params, seed);
    attachments.inclusion_k = spec.inclusion.k;
    attachments.linkers = choose_permanent_linkers(carving.cut_bonds, carving.removed_sites, spec.linkers.count, seed);
    attachments.linker_k = spec.linkers.k;
  }
  FiberScene scene = make_fiber_scene(std::move(net), spec.network.ks, spec.network.kb, std::move(attachments));
  scene.cavities = cavities;
  return scene;
}

void apply_boundary_shear(const FiberNetwork &net, double gamma, std::vector<double> &positions)
{
  for (int i = 0; i < net.num_nodes(); ++i)
    if (net.fixed[i]) positions[3 * i + 1] = net.position[i].y + gamma * net.position[i].z;
}

} // namespace sf
