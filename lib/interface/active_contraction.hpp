#pragma once
// Active shortening of linker rest lengths (paper, Eq. "active_linker_update"): at every
// update, l0 <- l_aim + q (l0 - l_aim) for each linker whose rest length is still above
// l_aim + stop_tolerance and whose current length l is within pause_stretch of l0 (a linker
// stretched further pauses; it is not removed).
#include <cstddef>

namespace sf {

struct ContractionRule {
  double aim = 0.2;             // l_aim = l_L0^tar
  double q = 0.99;              // geometric factor per update, in (0, 1)
  double stop_tolerance = 1e-3; // shortening ends once l0 <= l_aim + stop_tolerance
  double pause_stretch = 0.2;   // shortening pauses while |l - l0| > pause_stretch
};

// One update over n linkers; returns how many rest lengths were shortened.
std::size_t contract_rest_lengths(const ContractionRule &rule, const double *lengths, double *rest, std::size_t n);

// Whether every rest length has reached l_aim + stop_tolerance (paused ones may resume).
bool contraction_finished(const ContractionRule &rule, const double *rest, std::size_t n);

} // namespace sf
