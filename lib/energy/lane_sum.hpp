#pragma once
// sum_m element(m) over n independent elements, vectorised by `omp simd` (the file using it is
// compiled with -fopenmp-simd): each element writes only its own slots, and the sum runs in the
// vector lanes' order.
#include <cstddef>

namespace sf {

template <class Element>
[[gnu::always_inline]] inline double lane_sum(std::size_t n, Element element)
{
  double e = 0;
#pragma omp simd reduction(+ : e)
  for (std::size_t m = 0; m < n; ++m) e += element(m);
  return e;
}

} // namespace sf
