#pragma once
// sum_m element(m) over n independent elements. The elements are evaluated a batch at a time in
// an `omp simd` loop (the file using it is compiled with -fopenmp-simd; each element writes only
// its own slots), and their values are summed in eight fixed lanes, element m into lane m mod 8,
// combined pairwise at the end. The order does not depend on the vector width, so every
// instruction set gives the same sum.
#include <algorithm>
#include <cstddef>

namespace sf {

template <class Element>
[[gnu::always_inline]] inline double lane_sum(std::size_t n, Element element)
{
  constexpr std::size_t kLanes = 8, kBatch = 64 * kLanes;
  double lanes[kLanes] = {};
  double values[kBatch];
  for (std::size_t first = 0; first < n; first += kBatch) {
    const std::size_t count = std::min(kBatch, n - first);
#pragma omp simd
    for (std::size_t m = 0; m < count; ++m) values[m] = element(first + m);
    std::size_t m = 0;
    for (; m + kLanes <= count; m += kLanes)
      for (std::size_t l = 0; l < kLanes; ++l) lanes[l] += values[m + l];
    for (std::size_t l = 0; m + l < count; ++l) lanes[l] += values[m + l];
  }
  return ((lanes[0] + lanes[1]) + (lanes[2] + lanes[3])) + ((lanes[4] + lanes[5]) + (lanes[6] + lanes[7]));
}

} // namespace sf
