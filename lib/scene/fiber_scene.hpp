#pragma once
// A fiber-network scene: the network realisation, its cavities and the energy over the free
// nodes. Intact and voided scenes have the fiber terms only; the toy control adds a
// spring-network inclusion in each cavity (nodes after the fiber nodes) and permanent linkers.
// Nothing a scene does not use is built.
#include <memory>

#include "energy/energy.hpp"
#include "energy/fiber_term.hpp"
#include "inclusion/spring_inclusion.hpp"
#include "network/cavities.hpp"
#include "scene/scene_spec.hpp"

namespace sf {

// What is attached to the fiber network: inclusion (local node indices) and linkers as
// (fiber node, inclusion node) pairs; empty for intact and voided scenes.
struct Attachments {
  SpringInclusion inclusion;
  double inclusion_k = 10.0;
  std::vector<std::array<int, 2>> linkers;
  double linker_k = 1.0;
};

struct FiberScene {
  FiberNetwork network;
  std::vector<Cavity> cavities;
  SpringInclusion inclusion;           // node i of the inclusion is scene node first_inclusion_node() + i
  std::unique_ptr<Energy> energy;
  const FiberTerm *fiber = nullptr;    // owned by energy
  const SpringTerm *stretch = nullptr; // fiber's parts
  const BendTerm *bend = nullptr;
  const SpringTerm *inclusion_springs = nullptr; // toy control only
  SpringTerm *linkers = nullptr;                 // toy control only; rest lengths change
  int first_inclusion_node() const { return network.num_nodes(); }
  int num_nodes() const { return network.num_nodes() + inclusion.num_nodes(); }
  std::vector<double> reference_positions() const; // unsheared, all nodes
};

// The scene of a given network (used as is: no cavities carved, no renumbering). Linkers
// start force free (rest length = initial length).
FiberScene make_fiber_scene(FiberNetwork network, double ks, double kb, Attachments attachments = {});

// The network of one realisation with its cavities carved (cut bonds in the renumbered node
// order) and its nodes ordered for locality.
struct CarvedNetwork {
  FiberNetwork network;
  std::vector<Cavity> cavities;
  Carving carving;
};
CarvedNetwork build_carved_network(const SceneSpec &spec, std::uint64_t seed);

// Builds the scene of one realisation (seed = realisation seed): the same seed gives the
// same network whether cavities are carved or not, so matched scenes share it, and the same
// inclusion sites and linker endpoints whatever the inclusion type.
FiberScene build_fiber_scene(const SceneSpec &spec, std::uint64_t seed);

// Moves the fixed layers to shear strain gamma: y = y_ref + gamma z_ref (the +-H/2 layers
// move by +-gamma H/2); free nodes are not moved.
void apply_boundary_shear(const FiberNetwork &net, double gamma, std::vector<double> &positions);

} // namespace sf
