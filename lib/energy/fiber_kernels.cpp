// Compiled with -fno-trapping-math and -fopenmp-simd (CMakeLists.txt): the minimum-image
// selects if-convert and the element loops vectorise; values are unchanged by either flag.
#include "energy/fiber_kernels.hpp"

#include <algorithm>
#include <cmath>

#include "core/image_wrap.hpp"
#include "core/kernel_isa.hpp"
#include "energy/lane_sum.hpp"

namespace sf {

template <std::size_t R>
ElementTable<R>::ElementTable(const std::vector<std::array<int, R>> &elements, std::array<int, R> roles_in_order) : roles(roles_in_order)
{
  for (std::size_t r = 0; r < R; ++r) nodes[r].reserve(elements.size());
  for (const auto &element : elements)
    for (std::size_t r = 0; r < R; ++r) nodes[r].push_back(element[r]);
}

namespace {

// Minimum image of x_to - x_from, as Box::delta(x_from, x_to).
struct Arm {
  double x, y, z;
};
[[gnu::always_inline]] inline Arm arm(const ImageWrap &w, const double *__restrict x, int from, int to)
{
  return {w.x(x[3 * to] - x[3 * from]), w.y(x[3 * to + 1] - x[3 * from + 1]), w.z(x[3 * to + 2] - x[3 * from + 2])};
}

// One element pass: positions, the elements' node columns and the contribution columns.
struct PassArgs {
  ImageWrap w;
  const double *x;
  std::array<const int *, 3> node;
  std::array<double *, 3> c;
  std::size_t n;
};

template <std::size_t R>
PassArgs chunk_args(const Box &box, const double *x, const ElementTable<R> &t, ElementScratch<R> &s, std::size_t first, std::size_t count)
{
  PassArgs a{ImageWrap(box), x, {}, {s.contribution[0].data(), s.contribution[1].data(), s.contribution[2].data()}, count};
  for (std::size_t r = 0; r < R; ++r) a.node[r] = t.nodes[r].data() + first;
  return a;
}

// Adds the chunk's contributions to g element by element, each element's in `roles` order: the
// order of the one-pass loop.
template <std::size_t R>
void scatter_chunk(const ElementTable<R> &t, const ElementScratch<R> &s, std::size_t first, std::size_t count, double *g)
{
  const double *cx = s.contribution[0].data(), *cy = s.contribution[1].data(), *cz = s.contribution[2].data();
  for (std::size_t e = 0; e < count; ++e)
    for (int r : t.roles) {
      const int node = t.nodes[r][first + e];
      const std::size_t c = r * count + e;
      g[3 * node] += cx[c];
      g[3 * node + 1] += cy[c];
      g[3 * node + 2] += cz[c];
    }
}

// The element pass chunk by chunk, so that the contributions stay in the L1 cache until added.
template <std::size_t R, class Pass>
double chunked(const Box &box, const double *x, const ElementTable<R> &t, ElementScratch<R> &s, double *g, Pass pass)
{
  double e = 0;
  for (std::size_t first = 0; first < t.size(); first += kChunk) {
    const std::size_t count = std::min(kChunk, t.size() - first);
    e += pass(chunk_args(box, x, t, s, first, count), first);
    scatter_chunk(t, s, first, count, g);
  }
  return e;
}

[[gnu::always_inline]] inline double spring_body(const PassArgs a, const double *rest, double k)
{
  return lane_sum(a.n, [=](std::size_t b) {
    const auto [dx, dy, dz] = arm(a.w, a.x, a.node[0][b], a.node[1][b]);
    const double l = std::sqrt(dx * dx + dy * dy + dz * dz);
    const double s = l - rest[b];
    const double c = k * s / l;
    const double fx = c * dx, fy = c * dy, fz = c * dz; // dE/dx_j
    a.c[0][b] = -fx;
    a.c[1][b] = -fy;
    a.c[2][b] = -fz;
    a.c[0][a.n + b] = fx;
    a.c[1][a.n + b] = fy;
    a.c[2][a.n + b] = fz;
    return s * s;
  });
}

[[gnu::always_inline]] inline double bend_body(const PassArgs a, double k)
{
  return lane_sum(a.n, [=](std::size_t m) {
    // Arms a = x_i - x_j and b = x_k - x_j.
    const auto [ax, ay, az] = arm(a.w, a.x, a.node[1][m], a.node[0][m]);
    const auto [bx, by, bz] = arm(a.w, a.x, a.node[1][m], a.node[2][m]);
    const double aa = ax * ax + ay * ay + az * az, bb = bx * bx + by * by + bz * bz, ab = ax * bx + ay * by + az * bz;
    // One square root and one division per triplet: inv = 1/(|a||b|), 1/|a|^2 = |b|^2 inv^2.
    const double inv = 1.0 / std::sqrt(aa * bb);
    const double s = 1.0 + ab * inv;
    // dc/da = inv b - (ab/aa) inv a, dc/db = inv a - (ab/bb) inv b
    const double q = k * s * inv, inv2 = inv * inv;
    const double ca = ab * bb * inv2, cb = ab * aa * inv2;
    const double g[3][2] = {{q * (bx - ca * ax), q * (ax - cb * bx)}, {q * (by - ca * ay), q * (ay - cb * by)},
                            {q * (bz - ca * az), q * (az - cb * bz)}}; // [component][arm a, arm b]
    for (int c = 0; c < 3; ++c) {
      a.c[c][m] = g[c][0];
      a.c[c][a.n + m] = -(g[c][0] + g[c][1]);
      a.c[c][2 * a.n + m] = g[c][1];
    }
    return s * s;
  });
}

[[gnu::target("avx2")]] double spring_avx2(const PassArgs a, const double *rest, double k) { return spring_body(a, rest, k); }
double spring_portable(const PassArgs a, const double *rest, double k) { return spring_body(a, rest, k); }
[[gnu::target("avx2")]] double bend_avx2(const PassArgs a, double k) { return bend_body(a, k); }
double bend_portable(const PassArgs a, double k) { return bend_body(a, k); }

} // namespace

double spring_pass(const Box &box, const double *x, const ElementTable<2> &springs, const double *rest, double k,
                   ElementScratch<2> &scratch, double *g)
{
  const bool avx2 = avx2_kernels();
  return chunked(box, x, springs, scratch, g, [&](const PassArgs &a, std::size_t first) {
    return avx2 ? spring_avx2(a, rest + first, k) : spring_portable(a, rest + first, k);
  });
}

double bend_pass(const Box &box, const double *x, const ElementTable<3> &triplets, double k, ElementScratch<3> &scratch, double *g)
{
  const bool avx2 = avx2_kernels();
  return chunked(box, x, triplets, scratch, g, [&](const PassArgs &a, std::size_t) { return avx2 ? bend_avx2(a, k) : bend_portable(a, k); });
}

template struct ElementTable<2>;
template struct ElementTable<3>;

} // namespace sf
