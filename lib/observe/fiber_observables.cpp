#include "observe/fiber_observables.hpp"

namespace sf {

FiberObservables measure_fiber(const FiberScene &scene, const std::vector<double> &x, const std::vector<double> &reference,
                               double gamma)
{
  const Box &box = scene.network.box;
  FiberObservables o;
  o.e_stretch = scene.stretch->energy(box, x.data());
  o.e_bend = scene.bend->energy(box, x.data());
  o.e_fb = o.e_stretch + o.e_bend;
  double sum_tl = 0;
  scene.stretch->tension_sums(box, x.data(), &o.tension, &sum_tl);
  o.sigma = -sum_tl / box.norm_volume();

  const DofLayout &layout = scene.energy->layout();
  double u = 0;
  for (int node : layout.node_of_dof) {
    // Positions are never wrapped, so the raw difference is the displacement (a minimum
    // image would fold displacements beyond L/2 at large strain).
    Vec3 d = load(x.data(), node) - load(reference.data(), node);
    d.y -= gamma * reference[3 * node + 2];
    u += norm(d);
  }
  o.nonaffinity = layout.num_blocks() ? u / layout.num_blocks() : 0.0;
  return o;
}

} // namespace sf
