#pragma once
// Observables of the external fiber network at one relaxed state (paper, Methods
// "Mechanical and structural observables").
#include <vector>

#include "scene/fiber_scene.hpp"

namespace sf {

struct FiberObservables {
  double e_stretch = 0, e_bend = 0, e_fb = 0;
  double sigma = 0;       // -(1/V_norm) sum T_ij l_ij over fiber bonds (contractile < 0)
  double tension = 0;     // T_FB = sum T_ij
  double nonaffinity = 0; // U_NA: mean |dR - gamma z_ref e_y| over free fiber nodes
};

// Energies and linker state of what is attached to the network (toy control); zero otherwise.
struct AttachmentObservables {
  double e_inclusion = 0, e_linker = 0;
  double linker_length_mean = 0, linker_rest_mean = 0;
};

// `reference` is the node-indexed first analysed frame (the relaxed gamma = 0 state) and
// gamma the absolute imposed strain relative to it.
FiberObservables measure_fiber(const FiberScene &scene, const std::vector<double> &x, const std::vector<double> &reference,
                               double gamma);
AttachmentObservables measure_attachments(const FiberScene &scene, const std::vector<double> &x);

} // namespace sf
