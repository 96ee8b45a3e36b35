#include "scene/fiber_scene.hpp"

#include "network/fcc_builder.hpp"
#include "network/lammps_io.hpp"
#include "network/ordering.hpp"

namespace sf {

std::vector<double> FiberScene::reference_positions() const
{
  std::vector<double> x(3 * network.num_nodes());
  for (int i = 0; i < network.num_nodes(); ++i) {
    x[3 * i] = network.position[i].x;
    x[3 * i + 1] = network.position[i].y;
    x[3 * i + 2] = network.position[i].z;
  }
  return x;
}

FiberScene build_fiber_scene(const SceneSpec &spec, std::uint64_t seed)
{
  FiberScene scene;
  if (spec.network.read_lammps.empty()) scene.network = build_fcc_network({spec.network.L, spec.network.p, seed});
  else scene.network = read_lammps_data(spec.network.read_lammps);
  scene.cavities = place_cavities(scene.network.box, spec.cavities.count, spec.cavities.radius, seed);
  carve_cavities(scene.network, scene.cavities);
  scene.network.renumber(node_ordering(scene.network, parse_node_ordering(spec.network.ordering), seed));

  const FiberNetwork &net = scene.network;
  std::vector<std::uint8_t> used(net.num_nodes(), 0);
  for (const auto &b : net.bonds) used[b[0]] = used[b[1]] = 1;
  auto stretch = std::make_unique<SpringTerm>("FiberStretch", TermGroup::Fiber, net.bonds, spec.network.ks,
                                              std::vector<double>(net.bonds.size(), net.rest_length));
  auto bend = std::make_unique<BendTerm>(net.triplets, spec.network.kb);
  scene.stretch = stretch.get();
  scene.bend = bend.get();
  std::vector<std::unique_ptr<Term>> terms;
  terms.push_back(std::move(stretch));
  terms.push_back(std::move(bend));
  scene.energy = std::make_unique<Energy>(net.box, std::move(terms), make_dof_layout(net.fixed, used),
                                          scene.reference_positions());
  return scene;
}

void apply_boundary_shear(const FiberNetwork &net, double gamma, std::vector<double> &positions)
{
  for (int i = 0; i < net.num_nodes(); ++i)
    if (net.fixed[i]) positions[3 * i + 1] = net.position[i].y + gamma * net.position[i].z;
}

} // namespace sf
