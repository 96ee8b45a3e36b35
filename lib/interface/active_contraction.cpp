#include "interface/active_contraction.hpp"

#include <cmath>

#include "energy/spring_term.hpp"

namespace sf {

namespace {
bool still_shortening(const ContractionRule &rule, double rest) { return rest > rule.aim + rule.stop_tolerance; }
} // namespace

SpringRestLengths::SpringRestLengths(SpringTerm &springs) : springs_(springs), count_(springs.size()) {}

double SpringRestLengths::length(const Box &box, const double *x, std::size_t i) const { return springs_.length(box, x, i); }

double SpringRestLengths::rest_length(std::size_t i) const { return springs_.rest_lengths()[i]; }

void SpringRestLengths::set_rest_length(std::size_t i, double rest) { springs_.rest_lengths()[i] = rest; }

std::size_t contract(const ContractionRule &rule, const Box &box, const double *x, RestLengths &linkers)
{
  std::size_t shortened = 0;
  for (std::size_t i = 0; i < linkers.count(); ++i) {
    const double rest = linkers.rest_length(i);
    if (!still_shortening(rule, rest) || std::fabs(linkers.length(box, x, i) - rest) > rule.pause_stretch) continue;
    linkers.set_rest_length(i, rule.aim + rule.q * (rest - rule.aim));
    ++shortened;
  }
  return shortened;
}

bool contraction_finished(const ContractionRule &rule, const RestLengths &linkers)
{
  for (std::size_t i = 0; i < linkers.count(); ++i)
    if (still_shortening(rule, linkers.rest_length(i))) return false;
  return true;
}

} // namespace sf
