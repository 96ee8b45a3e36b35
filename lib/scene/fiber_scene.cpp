#include "scene/fiber_scene.hpp"

#include "network/fcc_builder.hpp"
#include "network/lammps_io.hpp"
#include "network/ordering.hpp"

namespace sf {

FiberScene make_fiber_scene(FiberNetwork network, double ks, double kb)
{
  FiberScene scene;
  scene.network = std::move(network);
  const FiberNetwork &net = scene.network;
  std::vector<std::uint8_t> used(net.num_nodes(), 0);
  for (const auto &b : net.bonds) used[b[0]] = used[b[1]] = 1;
  auto stretch = std::make_unique<SpringTerm>("FiberStretch", TermGroup::Fiber, net.bonds, ks,
                                              std::vector<double>(net.bonds.size(), net.rest_length));
  auto bend = std::make_unique<BendTerm>(net.triplets, kb);
  scene.stretch = stretch.get();
  scene.bend = bend.get();
  std::vector<std::unique_ptr<Term>> terms;
  terms.push_back(std::move(stretch));
  terms.push_back(std::move(bend));
  scene.energy = std::make_unique<Energy>(net.box, std::move(terms), make_dof_layout(net.fixed, used),
                                          net.flat_positions());
  return scene;
}

FiberScene build_fiber_scene(const SceneSpec &spec, std::uint64_t seed)
{
  FiberNetwork net = spec.network.read_lammps.empty() ? build_fcc_network({spec.network.L, spec.network.p, seed})
                                                      : read_lammps_data(spec.network.read_lammps);
  const std::vector<Cavity> cavities = place_cavities(net.box, spec.cavities.count, spec.cavities.radius, seed);
  carve_cavities(net, cavities);
  net.renumber(node_ordering(net, parse_node_ordering(spec.network.ordering), seed));
  FiberScene scene = make_fiber_scene(std::move(net), spec.network.ks, spec.network.kb);
  scene.cavities = cavities;
  return scene;
}

void apply_boundary_shear(const FiberNetwork &net, double gamma, std::vector<double> &positions)
{
  for (int i = 0; i < net.num_nodes(); ++i)
    if (net.fixed[i]) positions[3 * i + 1] = net.position[i].y + gamma * net.position[i].z;
}

} // namespace sf
