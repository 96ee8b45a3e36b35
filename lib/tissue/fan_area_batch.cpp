// Compiled with -fno-trapping-math and -fopenmp-simd (CMakeLists.txt): the minimum-image
// selects if-convert and the lane loops vectorise; values are unchanged by either flag. No FMA
// on any path, so every lane rounds exactly as the per-polygon kernels.
#include "tissue/fan_area_batch.hpp"

// GCC warns that a vector argument's ABI depends on the instruction set; every function here that
// takes or returns one is inlined, so none crosses a call.
#pragma GCC diagnostic ignored "-Wpsabi"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/image_wrap.hpp"
#include "core/kernel_isa.hpp"

namespace sf {

namespace {

constexpr int kLanes = 64; // polygons per block: a block's scratch stays in the L1 cache

// One block: `count` lanes of `size` vertices; per entry arrays at entry j * count + b.
struct BlockArgs {
  ImageWrap w;
  const double *x;
  const int *node;
  int size, count;
  double *ux, *uy, *uz, *gx, *gy, *gz;        // unwrapped vertices, area gradients
  double *area, *cx, *cy, *cz, *sx, *sy, *sz; // per lane: area, vertex mean, normal sum (then vector area)
  double *hx, *hy, *hz;                       // per lane: d area / d (vertex mean)
  double *rx, *ry, *rz;                       // per lane: the first vertex, read once
  double *out_area, *out_mean, *out_vector_area; // the block's polygons' (flat Vec3s); the last two may be null
  const FanAreaBatch::Sides *sides;              // null: no cell offsets and volume terms
  int first;                                     // the block's first polygon
  double *offset, *term;                         // per cell entry slot (offset: flat Vec3s)
};

// Lanes side by side: GCC's generic vectors, whose operators are IEEE operations lane by lane.
// Four in AVX2 registers (pairs of SSE2 registers in the portable build), eight in AVX-512 ones.
typedef double Four __attribute__((vector_size(32)));
typedef double Eight __attribute__((vector_size(64)));

template <class T> [[gnu::always_inline]] inline T load_lanes(const double *p)
{
  T v;
  __builtin_memcpy(&v, p, sizeof v);
  return v;
}
template <class T> [[gnu::always_inline]] inline void store_lanes(double *p, T v) { __builtin_memcpy(p, &v, sizeof v); }

// Correctly rounded square roots lane by lane (one vector instruction where the target has it).
[[gnu::always_inline]] inline double lane_sqrt(double v) { return std::sqrt(v); }
[[gnu::always_inline]] inline Four lane_sqrt(Four v) { return Four{std::sqrt(v[0]), std::sqrt(v[1]), std::sqrt(v[2]), std::sqrt(v[3])}; }
[[gnu::always_inline]] inline Eight lane_sqrt(Eight v) { return Eight{std::sqrt(v[0]), std::sqrt(v[1]), std::sqrt(v[2]), std::sqrt(v[3]), std::sqrt(v[4]), std::sqrt(v[5]), std::sqrt(v[6]), std::sqrt(v[7])}; }

// Triangles of T lanes (a double: one lane; Four, Eight: four, eight) from lane b on, a lane's
// whole fan at a time with its sums in registers. Triangle j is (vertex j - 1, vertex j) with arms e1, e2
// from the vertex mean: normal n = e1 x e2, h = n / (2 |n|) (0 for a degenerate triangle: a kink
// of the area, where 0 is a valid subgradient), gradients g1 = e2 x h (first vertex) and
// g2 = h x e1 (second). Vertex j is the second vertex of triangle j and the first of triangle
// j + 1, so its gradient g2_j + g1_j+1 is written as soon as triangle j + 1 is done (the mean's
// share is added after).
template <class T> [[gnu::always_inline]] inline void fan_lanes(const BlockArgs &a, int b)
{
  const int n = a.size, B = a.count;
  const T cx = load_lanes<T>(a.cx + b), cy = load_lanes<T>(a.cy + b), cz = load_lanes<T>(a.cz + b);
  const T zero{}, one = zero + 1.0, half = zero + 0.5;
  T area = zero, hsx = zero, hsy = zero, hsz = zero, nsx = zero, nsy = zero, nsz = zero;
  T firstx = zero, firsty = zero, firstz = zero, g2x = zero, g2y = zero, g2z = zero; // set by triangle 0
  for (int j = 0; j < n; ++j) {
    const int i = (j > 0 ? j - 1 : n - 1) * B + b, e = j * B + b;
    const T e1x = load_lanes<T>(a.ux + i) - cx, e1y = load_lanes<T>(a.uy + i) - cy, e1z = load_lanes<T>(a.uz + i) - cz;
    const T e2x = load_lanes<T>(a.ux + e) - cx, e2y = load_lanes<T>(a.uy + e) - cy, e2z = load_lanes<T>(a.uz + e) - cz;
    const T nx = e1y * e2z - e1z * e2y;
    const T ny = e1z * e2x - e1x * e2z;
    const T nz = e1x * e2y - e1y * e2x;
    const T len = lane_sqrt(nx * nx + ny * ny + nz * nz);
    const auto positive = len > zero; // false for 0 and NaN: flat
    const T q = half / (positive ? len : one);
    const T s = positive ? q : zero;
    const T hx = s * nx, hy = s * ny, hz = s * nz;
    const T g1x = e2y * hz - e2z * hy, g1y = e2z * hx - e2x * hz, g1z = e2x * hy - e2y * hx;
    if (j == 0) {
      firstx = g1x, firsty = g1y, firstz = g1z;
    } else {
      store_lanes(a.gx + i, g2x + g1x);
      store_lanes(a.gy + i, g2y + g1y);
      store_lanes(a.gz + i, g2z + g1z);
    }
    g2x = hy * e1z - hz * e1y, g2y = hz * e1x - hx * e1z, g2z = hx * e1y - hy * e1x;
    area += len;
    hsx -= g1x + g2x;
    hsy -= g1y + g2y;
    hsz -= g1z + g2z;
    nsx += nx;
    nsy += ny;
    nsz += nz;
  }
  const int last = (n - 1) * B + b;
  store_lanes(a.gx + last, g2x + firstx);
  store_lanes(a.gy + last, g2y + firsty);
  store_lanes(a.gz + last, g2z + firstz);
  store_lanes(a.area + b, area);
  store_lanes(a.hx + b, hsx), store_lanes(a.hy + b, hsy), store_lanes(a.hz + b, hsz);
  store_lanes(a.sx + b, nsx), store_lanes(a.sy + b, nsy), store_lanes(a.sz + b, nsz);
}

// Whole vectors of lanes, then the block's last lanes one at a time.
template <class V> [[gnu::always_inline]] inline void fan_triangles(const BlockArgs &a)
{
  constexpr int W = sizeof(V) / sizeof(double);
  int b = 0;
  for (; b + W <= a.count; b += W) fan_lanes<V>(a, b);
  for (; b < a.count; ++b) fan_lanes<double>(a, b);
}

// fan_area (and its gradient) for every lane: the unwrap, the vertex mean, the triangles in
// vectors V, then each vertex's share of the mean.
template <class V> [[gnu::always_inline]] inline void fan_block_body(const BlockArgs a)
{
  const int n = a.size, B = a.count;
  const double inverse_size = 1.0 / n;
#pragma omp simd
  for (int b = 0; b < B; ++b) {
    const int r = 3 * a.node[b];
    a.rx[b] = a.x[r], a.ry[b] = a.x[r + 1], a.rz[b] = a.x[r + 2];
    a.ux[b] = a.uy[b] = a.uz[b] = 0.0;
    a.cx[b] = a.cy[b] = a.cz[b] = 0.0;
  }
  for (int j = 1; j < n; ++j) {
    const int e = j * B;
#pragma omp simd
    for (int b = 0; b < B; ++b) {
      const int q = 3 * a.node[e + b];
      a.ux[e + b] = a.w.x(a.x[q] - a.rx[b]);
      a.uy[e + b] = a.w.y(a.x[q + 1] - a.ry[b]);
      a.uz[e + b] = a.w.z(a.x[q + 2] - a.rz[b]);
    }
  }
  for (int j = 0; j < n; ++j) {
    const int e = j * B;
#pragma omp simd
    for (int b = 0; b < B; ++b) {
      a.cx[b] += a.ux[e + b];
      a.cy[b] += a.uy[e + b];
      a.cz[b] += a.uz[e + b];
    }
  }
#pragma omp simd
  for (int b = 0; b < B; ++b) {
    a.cx[b] = inverse_size * a.cx[b];
    a.cy[b] = inverse_size * a.cy[b];
    a.cz[b] = inverse_size * a.cz[b];
  }
  fan_triangles<V>(a);
#pragma omp simd
  for (int b = 0; b < B; ++b) {
    a.hx[b] = inverse_size * a.hx[b]; // the mean's share of each vertex
    a.hy[b] = inverse_size * a.hy[b];
    a.hz[b] = inverse_size * a.hz[b];
    a.out_area[b] = 0.5 * a.area[b];
    a.sx[b] = 0.5 * a.sx[b]; // the vector area, from here on
    a.sy[b] = 0.5 * a.sy[b];
    a.sz[b] = 0.5 * a.sz[b];
  }
  if (a.out_mean)
#pragma omp simd
    for (int b = 0; b < B; ++b) a.out_mean[3 * b] = a.cx[b], a.out_mean[3 * b + 1] = a.cy[b], a.out_mean[3 * b + 2] = a.cz[b];
  if (a.out_vector_area)
#pragma omp simd
    for (int b = 0; b < B; ++b) a.out_vector_area[3 * b] = a.sx[b], a.out_vector_area[3 * b + 1] = a.sy[b], a.out_vector_area[3 * b + 2] = a.sz[b];
  if (a.sides) // each side's offset Box::delta(r, u_0) + c and term s (o . S), as the scalar loop
    for (int k = 0; k < 2; ++k) {
      const int *reference = a.sides->reference[k].data() + a.first, *slot = a.sides->slot[k].data() + a.first;
      const double *sign = a.sides->sign[k].data() + a.first;
#pragma omp simd
      for (int b = 0; b < B; ++b) {
        const int r = 3 * reference[b], o = slot[b];
        const double ox = a.w.x(a.rx[b] - a.x[r]) + a.cx[b], oy = a.w.y(a.ry[b] - a.x[r + 1]) + a.cy[b],
                     oz = a.w.z(a.rz[b] - a.x[r + 2]) + a.cz[b];
        a.offset[3 * o] = ox, a.offset[3 * o + 1] = oy, a.offset[3 * o + 2] = oz;
        a.term[o] = sign[b] * (ox * a.sx[b] + oy * a.sy[b] + oz * a.sz[b]);
      }
    }
  for (int j = 0; j < n; ++j) {
    const int e = j * B;
#pragma omp simd
    for (int b = 0; b < B; ++b) {
      a.gx[e + b] += a.hx[b];
      a.gy[e + b] += a.hy[b];
      a.gz[e + b] += a.hz[b];
    }
  }
}

// add_gradient's contributions of one block: per entry sigma dA/du_k + share + (u_{k+1} - u_{k-1}) x w
// with the lane's coefficients.
struct ContributionArgs {
  int size, count;
  const double *ux, *uy, *uz, *gx, *gy, *gz; // the block's entries, from evaluate
  const double *sigma, *share_x, *share_y, *share_z, *w_x, *w_y, *w_z; // per lane
  double *out_x, *out_y, *out_z; // per entry
};

[[gnu::always_inline]] inline void contribution_block_body(const ContributionArgs a)
{
  const int n = a.size, B = a.count;
  for (int j = 0; j < n; ++j) {
    const int e = j * B, next = (j + 1 < n ? j + 1 : 0) * B, previous = (j > 0 ? j - 1 : n - 1) * B;
#pragma omp simd
    for (int b = 0; b < B; ++b) {
      const double dx = a.ux[next + b] - a.ux[previous + b], dy = a.uy[next + b] - a.uy[previous + b],
                   dz = a.uz[next + b] - a.uz[previous + b];
      const double s = a.sigma[b], wx = a.w_x[b], wy = a.w_y[b], wz = a.w_z[b];
      a.out_x[e + b] = (s * a.gx[e + b] + a.share_x[b]) + (dy * wz - dz * wy);
      a.out_y[e + b] = (s * a.gy[e + b] + a.share_y[b]) + (dz * wx - dx * wz);
      a.out_z[e + b] = (s * a.gz[e + b] + a.share_z[b]) + (dx * wy - dy * wx);
    }
  }
}

[[gnu::target("avx512f,avx512dq,avx512vl,prefer-vector-width=512")]] void fan_block_avx512(const BlockArgs a) { fan_block_body<Eight>(a); }
[[gnu::target("avx2")]] void fan_block_avx2(const BlockArgs a) { fan_block_body<Four>(a); }
void fan_block_portable(const BlockArgs a) { fan_block_body<Four>(a); }

void fan_block(KernelIsa isa, const BlockArgs &a)
{
  if (isa == KernelIsa::Avx512) return fan_block_avx512(a);
  isa == KernelIsa::Avx2 ? fan_block_avx2(a) : fan_block_portable(a);
}
[[gnu::target("avx2")]] void contribution_block_avx2(const ContributionArgs a) { contribution_block_body(a); }
void contribution_block_portable(const ContributionArgs a) { contribution_block_body(a); }

// Per-lane scratch slots: evaluate's sums, or add_gradient's coefficients.
enum Lane { kArea, kMeanX, kMeanY, kMeanZ, kSumX, kSumY, kSumZ, kMeanShareX, kMeanShareY, kMeanShareZ, kFirstX, kFirstY, kFirstZ, kLaneSlots };
enum CoefficientLane { kShareX = 0, kShareY, kShareZ, kWX, kWY, kWZ };

std::array<double *, kLaneSlots> lane_slots(std::vector<double> &lanes)
{
  std::array<double *, kLaneSlots> slot;
  for (int s = 0; s < kLaneSlots; ++s) slot[s] = lanes.data() + s * kLanes;
  return slot;
}

} // namespace

FanAreaBatch::FanAreaBatch(const std::vector<int> &loop_offsets, const std::vector<int> &loop_nodes)
{
  const int polygons = static_cast<int>(loop_offsets.size()) - 1;
  const auto size = [&](int p) { return loop_offsets[p + 1] - loop_offsets[p]; };
  int largest = 0;
  for (int first = 0, count; first < polygons; first += count) {
    count = 1;
    while (count < kLanes && first + count < polygons && size(first + count) == size(first)) ++count;
    if (first + count < polygons && size(first + count) < size(first))
      throw std::logic_error("FanAreaBatch: polygons must come in non-decreasing vertex count (by_vertex_count)");
    blocks_.push_back({size(first), count, first, static_cast<int>(block_node_.size())});
    for (int j = 0; j < size(first); ++j)
      for (int b = 0; b < count; ++b) {
        const int entry = loop_offsets[first + b] + j;
        block_node_.push_back(loop_nodes[entry]);
        loop_entry_.push_back(entry);
      }
    largest = std::max(largest, size(first) * count);
  }
  for (auto *v : {&u_, &grad_})
    for (auto &c : *v) c.resize(block_node_.size());
  for (auto &c : contribution_) c.resize(largest);
  lanes_.resize(kLaneSlots * kLanes);
}

void FanAreaBatch::evaluate(const Box &box, const double *x, double *area, Vec3 *mean, Vec3 *vector_area, const Sides *sides,
                            Vec3 *offset, double *term) const
{
  const KernelIsa isa = kernel_isa();
  const std::array<double *, kLaneSlots> lane = lane_slots(lanes_);
  for (const Block &k : blocks_) {
    const int e = k.entry;
    const BlockArgs a{ImageWrap(box), x, block_node_.data() + e, k.size, k.count,
                      u_[0].data() + e, u_[1].data() + e, u_[2].data() + e, grad_[0].data() + e, grad_[1].data() + e, grad_[2].data() + e,
                      lane[kArea], lane[kMeanX], lane[kMeanY], lane[kMeanZ], lane[kSumX], lane[kSumY], lane[kSumZ],
                      lane[kMeanShareX], lane[kMeanShareY], lane[kMeanShareZ], lane[kFirstX], lane[kFirstY], lane[kFirstZ],
                      area + k.first, mean ? &mean[k.first].x : nullptr, vector_area ? &vector_area[k.first].x : nullptr,
                      sides, k.first, offset ? &offset[0].x : nullptr, term};
    fan_block(isa, a);
  }
}

void FanAreaBatch::area_gradient(Vec3 *grad) const
{
  for (std::size_t e = 0; e < loop_entry_.size(); ++e) grad[loop_entry_[e]] = {grad_[0][e], grad_[1][e], grad_[2][e]};
}

void FanAreaBatch::add_gradient(const double *sigma, const Vec3 *share, const Vec3 *w, double *g) const
{
  const bool avx2 = avx2_kernels();
  const std::array<double *, kLaneSlots> lane = lane_slots(lanes_);
  for (const Block &k : blocks_) {
    for (int b = 0; b < k.count; ++b) {
      const int p = k.first + b;
      lane[kShareX][b] = share[p].x, lane[kShareY][b] = share[p].y, lane[kShareZ][b] = share[p].z;
      lane[kWX][b] = w[p].x, lane[kWY][b] = w[p].y, lane[kWZ][b] = w[p].z;
    }
    const int e = k.entry;
    const ContributionArgs a{k.size, k.count, u_[0].data() + e, u_[1].data() + e, u_[2].data() + e,
                             grad_[0].data() + e, grad_[1].data() + e, grad_[2].data() + e,
                             sigma + k.first, lane[kShareX], lane[kShareY], lane[kShareZ], lane[kWX], lane[kWY], lane[kWZ],
                             contribution_[0].data(), contribution_[1].data(), contribution_[2].data()};
    avx2 ? contribution_block_avx2(a) : contribution_block_portable(a);
    for (int i = 0; i < k.size * k.count; ++i) add_to(g, block_node_[e + i], {a.out_x[i], a.out_y[i], a.out_z[i]});
  }
}

} // namespace sf
