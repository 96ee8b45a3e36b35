#include "interface/active_contraction.hpp"

#include <cmath>

namespace sf {

namespace {
bool still_shortening(const ContractionRule &rule, double rest) { return rest > rule.aim + rule.stop_tolerance; }
} // namespace

std::size_t contract_rest_lengths(const ContractionRule &rule, const double *lengths, double *rest, std::size_t n)
{
  std::size_t shortened = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!still_shortening(rule, rest[i]) || std::fabs(lengths[i] - rest[i]) > rule.pause_stretch) continue;
    rest[i] = rule.aim + rule.q * (rest[i] - rule.aim);
    ++shortened;
  }
  return shortened;
}

bool contraction_finished(const ContractionRule &rule, const double *rest, std::size_t n)
{
  for (std::size_t i = 0; i < n; ++i)
    if (still_shortening(rule, rest[i])) return false;
  return true;
}

} // namespace sf
