// Whole nodes (block 3) go four at a time through GCC generic vectors: three vectors hold the
// twelve entries of nodes k..k+3, and lane l of a node quantity is node k + l, which is the lane
// order of the scalar loop that takes the remaining nodes (and block 1). Every operation is the
// scalar one lane by lane (no FMA, exact shuffles), so each instruction set gives the same bits.
#include "solve/fire_passes.hpp"

// GCC warns that a vector argument's ABI depends on the instruction set; every function here that
// takes or returns one is inlined, so none crosses a call.
#pragma GCC diagnostic ignored "-Wpsabi"

#include "core/kernel_isa.hpp"

namespace sf {
namespace {

using Four = double __attribute__((vector_size(32)));
using FourMask = decltype(Four{} < Four{}); // a true lane is -1

// Four partial sums (or maxima), one per node lane.
struct Lanes {
  double s[4] = {0.0, 0.0, 0.0, 0.0};
  double sum() const { return (s[0] + s[1]) + (s[2] + s[3]); }
  double max() const { return larger(larger(s[0], s[1]), larger(s[2], s[3])); }
  static double larger(double a, double b) { return a < b ? b : a; }
  [[gnu::always_inline]] void set(Four v)
  {
    for (int l = 0; l < 4; ++l) s[l] = v[l];
  }
};

// The entries of nodes k..k+3 as three vectors, and back.
struct Nodes4 {
  Four a, b, c;
};
[[gnu::always_inline]] inline Nodes4 load4(const double *p)
{
  Nodes4 n;
  __builtin_memcpy(&n.a, p, sizeof(Four));
  __builtin_memcpy(&n.b, p + 4, sizeof(Four));
  __builtin_memcpy(&n.c, p + 8, sizeof(Four));
  return n;
}
[[gnu::always_inline]] inline void store4(double *p, const Nodes4 &n)
{
  __builtin_memcpy(p, &n.a, sizeof(Four));
  __builtin_memcpy(p + 4, &n.b, sizeof(Four));
  __builtin_memcpy(p + 8, &n.c, sizeof(Four));
}
[[gnu::always_inline]] inline Nodes4 operator*(const Nodes4 &u, const Nodes4 &v) { return {u.a * v.a, u.b * v.b, u.c * v.c}; }

// Per node (lane l = node k + l): (e_x + e_y) + e_z of the entries e, the scalar node_dot order.
[[gnu::always_inline]] inline Four node_sums(const Nodes4 &e)
{
  const Four x = __builtin_shuffle(__builtin_shuffle(e.a, e.b, FourMask{0, 3, 6, 6}), e.c, FourMask{0, 1, 2, 5});
  const Four y = __builtin_shuffle(__builtin_shuffle(e.a, e.b, FourMask{1, 4, 7, 7}), e.c, FourMask{0, 1, 2, 6});
  const Four z = __builtin_shuffle(__builtin_shuffle(e.a, e.b, FourMask{2, 5, 5, 5}), e.c, FourMask{0, 1, 4, 7});
  return (x + y) + z;
}

// A per-node mask (lane l) spread over the node's three entries.
[[gnu::always_inline]] inline void spread(FourMask m, FourMask *a, FourMask *b, FourMask *c)
{
  *a = __builtin_shuffle(m, FourMask{0, 0, 0, 1});
  *b = __builtin_shuffle(m, FourMask{1, 1, 2, 2});
  *c = __builtin_shuffle(m, FourMask{2, 3, 3, 3});
}
[[gnu::always_inline]] inline Four select(FourMask m, Four yes, Four no) { return m ? yes : no; }

// g_k . v_k over the node's entries in order.
template <int Block>
[[gnu::always_inline]] inline double node_dot(const double *a, const double *b)
{
  double p = a[0] * b[0];
  for (int j = 1; j < Block; ++j) p += a[j] * b[j];
  return p;
}

// The nodes the vector loops take (k..k+3 for k = 0, 4, ...); the scalar loops take the rest in
// order, node k in lane k mod 4.
template <int Block>
constexpr std::size_t vector_nodes(std::size_t nodes)
{
  return Block == 3 ? nodes / 4 * 4 : 0;
}

template <int Block>
[[gnu::always_inline]] inline GradientSums gradient_sums_body(const double *__restrict g, const double *__restrict v, std::size_t n)
{
  const std::size_t nodes = n / Block, vector_end = vector_nodes<Block>(nodes);
  Four gv4 = {}, gg4 = {};
  FourMask up4 = {};
  for (std::size_t k = 0; k < vector_end; k += 4) {
    const Nodes4 gk = load4(g + 3 * k);
    const Four p = node_sums(gk * load4(v + 3 * k));
    gv4 += p;
    gg4 += node_sums(gk * gk);
    up4 -= p > 0.0;
  }
  Lanes gv, gg;
  gv.set(gv4);
  gg.set(gg4);
  std::size_t uphill = static_cast<std::size_t>((up4[0] + up4[1]) + (up4[2] + up4[3]));
  for (std::size_t k = vector_end; k < nodes; ++k) {
    const double *gk = g + Block * k, *vk = v + Block * k;
    const double p = node_dot<Block>(gk, vk);
    gv.s[k % 4] += p;
    gg.s[k % 4] += node_dot<Block>(gk, gk);
    uphill += p > 0.0;
  }
  return {gv.sum(), gg.sum(), uphill};
}

template <int Block>
[[gnu::always_inline]] inline double velocity_pass_body(const double *__restrict g, double *__restrict v, double *__restrict dx, std::size_t n,
                                                        double dt, bool uphill, bool local, std::size_t *restarted)
{
  const std::size_t nodes = n / Block, vector_end = vector_nodes<Block>(nodes);
  const double half = -0.5 * dt;
  Four vv4 = {};
  FourMask alone4 = {};
  for (std::size_t k = 0; k < vector_end; k += 4) {
    const Nodes4 gk = load4(g + 3 * k);
    Nodes4 vk = load4(v + 3 * k), dk;
    const FourMask alone = local && !uphill ? node_sums(gk * vk) > 0.0 : FourMask{};
    alone4 -= alone;
    FourMask ma, mb, mc;
    spread(uphill ? ~FourMask{} : alone, &ma, &mb, &mc);
    const Four zero = {};
    dk.a = select(ma, half * vk.a, zero);
    dk.b = select(mb, half * vk.b, zero);
    dk.c = select(mc, half * vk.c, zero);
    vk.a = select(ma, zero, vk.a) - dt * gk.a;
    vk.b = select(mb, zero, vk.b) - dt * gk.b;
    vk.c = select(mc, zero, vk.c) - dt * gk.c;
    store4(dx + 3 * k, dk);
    store4(v + 3 * k, vk);
    vv4 += node_sums(vk * vk);
  }
  Lanes vv;
  vv.set(vv4);
  std::size_t alone = static_cast<std::size_t>((alone4[0] + alone4[1]) + (alone4[2] + alone4[3]));
  for (std::size_t k = vector_end; k < nodes; ++k) {
    const double *gk = g + Block * k;
    double *vk = v + Block * k, *dk = dx + Block * k;
    const bool restart = uphill || (local && node_dot<Block>(gk, vk) > 0.0);
    alone += restart && !uphill;
    for (int j = 0; j < Block; ++j) {
      dk[j] = restart ? half * vk[j] : 0.0;
      vk[j] = (restart ? 0.0 : vk[j]) - dt * gk[j];
    }
    vv.s[k % 4] += node_dot<Block>(vk, vk);
  }
  *restarted += alone;
  return vv.sum();
}

template <int Block>
[[gnu::always_inline]] inline double mixing_pass_body(const double *__restrict g, double *__restrict v, double *__restrict dx, std::size_t n,
                                                      double dt, double alpha, double mix)
{
  const std::size_t nodes = n / Block, vector_end = vector_nodes<Block>(nodes);
  const double keep = 1.0 - alpha;
  Four largest4 = {};
  for (std::size_t k = 0; k < vector_end; k += 4) {
    const Nodes4 gk = load4(g + 3 * k);
    Nodes4 vk = load4(v + 3 * k), dk = load4(dx + 3 * k);
    vk.a = keep * vk.a - mix * gk.a;
    vk.b = keep * vk.b - mix * gk.b;
    vk.c = keep * vk.c - mix * gk.c;
    dk.a += dt * vk.a;
    dk.b += dt * vk.b;
    dk.c += dt * vk.c;
    store4(v + 3 * k, vk);
    store4(dx + 3 * k, dk);
    const Four s = node_sums(dk * dk);
    largest4 = largest4 < s ? s : largest4;
  }
  Lanes largest;
  largest.set(largest4);
  for (std::size_t k = vector_end; k < nodes; ++k) {
    const double *gk = g + Block * k;
    double *vk = v + Block * k, *dk = dx + Block * k;
    for (int j = 0; j < Block; ++j) {
      vk[j] = keep * vk[j] - mix * gk[j];
      dk[j] += dt * vk[j];
    }
    largest.s[k % 4] = Lanes::larger(largest.s[k % 4], node_dot<Block>(dk, dk));
  }
  return largest.max();
}

// One call of a pass: its arguments and its results.
enum class Pass { Gradient, Velocity, Mixing };
struct PassCall {
  const double *g = nullptr;
  const double *v_read = nullptr; // Pass::Gradient's velocities
  double *v = nullptr;            // the other passes update them
  double *dx = nullptr;
  std::size_t n = 0;
  double dt = 0, alpha = 0, mix = 0;
  bool uphill = false, local = false;
  GradientSums sums{};
  double result = 0;
  std::size_t restarted = 0;
};

template <int Block>
[[gnu::always_inline]] inline void run(Pass pass, PassCall &c)
{
  switch (pass) {
  case Pass::Gradient: c.sums = gradient_sums_body<Block>(c.g, c.v_read, c.n); break;
  case Pass::Velocity: c.result = velocity_pass_body<Block>(c.g, c.v, c.dx, c.n, c.dt, c.uphill, c.local, &c.restarted); break;
  case Pass::Mixing: c.result = mixing_pass_body<Block>(c.g, c.v, c.dx, c.n, c.dt, c.alpha, c.mix); break;
  }
}

// Whole nodes on each instruction set (the same bits on each); partial nodes (block 1) portable.
[[gnu::target("avx512f,avx512dq,avx512vl")]] void run_avx512(Pass pass, PassCall &c) { run<3>(pass, c); }
[[gnu::target("avx2")]] void run_avx2(Pass pass, PassCall &c) { run<3>(pass, c); }
void run_portable(Pass pass, PassCall &c) { run<3>(pass, c); }

PassCall run(Pass pass, int block, PassCall c)
{
  if (block != 3) run<1>(pass, c);
  else if (kernel_isa() == KernelIsa::Avx512) run_avx512(pass, c);
  else if (kernel_isa() == KernelIsa::Avx2) run_avx2(pass, c);
  else run_portable(pass, c);
  return c;
}

} // namespace

GradientSums gradient_sums(const double *g, const double *v, std::size_t n, int block)
{
  return run(Pass::Gradient, block, {.g = g, .v_read = v, .n = n}).sums;
}

double velocity_pass(const double *g, double *v, double *dx, std::size_t n, int block, double dt, bool uphill, bool local,
                     std::size_t *restarted)
{
  const PassCall c = run(Pass::Velocity, block, {.g = g, .v = v, .dx = dx, .n = n, .dt = dt, .uphill = uphill, .local = local});
  *restarted += c.restarted;
  return c.result;
}

double mixing_pass(const double *g, double *v, double *dx, std::size_t n, int block, double dt, double alpha, double mix)
{
  return run(Pass::Mixing, block, {.g = g, .v = v, .dx = dx, .n = n, .dt = dt, .alpha = alpha, .mix = mix}).result;
}

} // namespace sf
