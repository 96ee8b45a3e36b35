#include "observe/fiber_observables.hpp"

namespace sf {

FiberObservables measure_fiber(const FiberScene &scene, const std::vector<double> &x, const std::vector<double> &reference,
                               double gamma)
{
  const Box &box = scene.network.box;
  FiberObservables o;
  o.e_stretch = scene.stretch->energy(box, x.data());
  o.e_bend = scene.bend->energy(box, x.data());
  o.e_fb = scene.energy->group_energy(TermGroup::Fiber, x.data()); // E_FB as the relaxer's criterion sums it
  double sum_tl = 0;
  scene.stretch->tension_sums(box, x.data(), &o.tension, &sum_tl);
  o.sigma = -sum_tl / box.norm_volume();

  const DofLayout &layout = scene.energy->layout();
  double u = 0;
  int free_fiber_nodes = 0;
  for (int node : layout.node_of_dof) {
    if (node >= scene.network.num_nodes()) continue; // U_NA counts fiber nodes only
    ++free_fiber_nodes;
    // Positions are never wrapped, so the raw difference is the displacement (a minimum
    // image would fold displacements beyond L/2 at large strain).
    Vec3 d = load(x.data(), node) - load(reference.data(), node);
    d.y -= gamma * reference[3 * node + 2];
    u += norm(d);
  }
  o.nonaffinity = free_fiber_nodes ? u / free_fiber_nodes : 0.0;
  return o;
}

AttachmentObservables measure_attachments(const FiberScene &scene, const std::vector<double> &x)
{
  const Box &box = scene.network.box;
  AttachmentObservables a;
  if (scene.inclusion_springs) a.e_inclusion = scene.inclusion_springs->energy(box, x.data());
  if (!scene.linkers || scene.linkers->size() == 0) return a;
  a.e_linker = scene.linkers->energy(box, x.data());
  std::vector<double> l(scene.linkers->size());
  scene.linkers->lengths(box, x.data(), l.data());
  for (std::size_t i = 0; i < l.size(); ++i) {
    a.linker_length_mean += l[i] / l.size();
    a.linker_rest_mean += scene.linkers->rest_lengths()[i] / l.size();
  }
  return a;
}

} // namespace sf
