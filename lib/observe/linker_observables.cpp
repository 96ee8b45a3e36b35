#include "observe/linker_observables.hpp"

#include <cmath>

namespace sf {

LinkerObservables measure_linkers(const PolygonLinkerTerm &term, const Box &box, const double *x)
{
  LinkerObservables o;
  o.count = static_cast<int>(term.linkers().size());
  if (o.count == 0) return o;
  double s_l = 0;
  for (int i = 0; i < o.count; ++i) {
    const double l = term.length(box, x, i), l0 = term.linkers()[i].rest_length;
    const double f = term.stiffness() * (l - l0); // one linker per fiber node: its force is the node's
    s_l += f * f;
    o.length_mean += l / o.count;
    o.rest_mean += l0 / o.count;
  }
  o.energy = term.energy(box, x);
  o.force = std::sqrt(s_l / (3.0 * kReferenceLinkerCount));
  return o;
}

} // namespace sf
