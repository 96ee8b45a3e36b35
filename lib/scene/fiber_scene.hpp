#pragma once
// A fiber-network scene (intact or voided): the network realisation, its cavities and the
// energy (stretching + angular terms) over the free nodes. Nothing else is built.
#include <memory>

#include "energy/bend_term.hpp"
#include "energy/energy.hpp"
#include "energy/spring_term.hpp"
#include "network/cavities.hpp"
#include "scene/scene_spec.hpp"

namespace sf {

struct FiberScene {
  FiberNetwork network;
  std::vector<Cavity> cavities;
  std::unique_ptr<Energy> energy;
  const SpringTerm *stretch = nullptr; // owned by energy
  const BendTerm *bend = nullptr;
  std::vector<double> reference_positions() const { return network.flat_positions(); } // unsheared
};

// The scene of a given network (used as is: no cavities carved, no renumbering).
FiberScene make_fiber_scene(FiberNetwork network, double ks, double kb);

// Builds the scene of one realisation (seed = realisation seed): the same seed gives the
// same network whether cavities are carved or not, so matched scenes share it.
FiberScene build_fiber_scene(const SceneSpec &spec, std::uint64_t seed);

// Moves the fixed layers to shear strain gamma: y = y_ref + gamma z_ref (the +-H/2 layers
// move by +-gamma H/2); free nodes are not moved.
void apply_boundary_shear(const FiberNetwork &net, double gamma, std::vector<double> &positions);

} // namespace sf
