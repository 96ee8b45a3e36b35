// Compiled with -fno-trapping-math and -fopenmp-simd (CMakeLists.txt): the minimum-image
// selects if-convert and the lane loops vectorise; values are unchanged by either flag. No FMA
// on either path, so every lane rounds exactly as the per-polygon kernels.
#include "tissue/fan_area_batch.hpp"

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
  double *area, *cx, *cy, *cz, *sx, *sy, *sz; // per lane: area, vertex mean, vector area
  double *hx, *hy, *hz;                       // per lane: d area / d (vertex mean)
  double *rx, *ry, *rz;                       // per lane: the first vertex, read once
  double *fx, *fy, *fz, *px, *py, *pz;        // per lane: triangle 0's first-vertex gradient, the last second-vertex one
};

// One fan triangle of every lane: (vertex i, vertex e) with arms e1, e2 from the vertex mean:
// normal n = e1 x e2, h = n / (2 |n|) (0 for a degenerate triangle: a kink of the area, where 0
// is a valid subgradient), gradients g1 = e2 x h (first vertex) and g2 = h x e1 (second). Adds to
// the lane sums and keeps g2 for the next triangle; g1 completes vertex i's gradient (at entry
// i: the kept g2 + g1), or, for the first triangle, is kept for the last vertex.
template <bool kFirstTriangle> [[gnu::always_inline]] inline void fan_triangle(const BlockArgs &a, int i, int e)
{
#pragma omp simd
  for (int b = 0; b < a.count; ++b) {
    const double e1x = a.ux[i + b] - a.cx[b], e1y = a.uy[i + b] - a.cy[b], e1z = a.uz[i + b] - a.cz[b];
    const double e2x = a.ux[e + b] - a.cx[b], e2y = a.uy[e + b] - a.cy[b], e2z = a.uz[e + b] - a.cz[b];
    const double nx = e1y * e2z - e1z * e2y;
    const double ny = e1z * e2x - e1x * e2z;
    const double nz = e1x * e2y - e1y * e2x;
    const double len = std::sqrt(nx * nx + ny * ny + nz * nz);
    const bool flat = !(len > 0);
    const double q = 0.5 / (flat ? 1.0 : len); // always executed: a select, not a branch
    const double s = flat ? 0.0 : q;
    const double hx = s * nx, hy = s * ny, hz = s * nz;
    const double g1x = e2y * hz - e2z * hy, g1y = e2z * hx - e2x * hz, g1z = e2x * hy - e2y * hx;
    const double g2x = hy * e1z - hz * e1y, g2y = hz * e1x - hx * e1z, g2z = hx * e1y - hy * e1x;
    if constexpr (kFirstTriangle) {
      a.fx[b] = g1x, a.fy[b] = g1y, a.fz[b] = g1z;
    } else {
      a.gx[i + b] = a.px[b] + g1x;
      a.gy[i + b] = a.py[b] + g1y;
      a.gz[i + b] = a.pz[b] + g1z;
    }
    a.px[b] = g2x, a.py[b] = g2y, a.pz[b] = g2z;
    a.area[b] += len;
    a.hx[b] -= g1x + g2x;
    a.hy[b] -= g1y + g2y;
    a.hz[b] -= g1z + g2z;
    a.sx[b] += nx;
    a.sy[b] += ny;
    a.sz[b] += nz;
  }
}

// fan_area (and its gradient) for every lane. Triangle j is (vertex j - 1, vertex j); vertex j
// is the second vertex of triangle j and the first of triangle j + 1, so its gradient is
// (g2_j + g1_j+1) + the mean's share, written as soon as triangle j + 1 is done.
[[gnu::always_inline]] inline void fan_block_body(const BlockArgs a)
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
    a.area[b] = a.hx[b] = a.hy[b] = a.hz[b] = a.sx[b] = a.sy[b] = a.sz[b] = 0.0;
  }
  fan_triangle<true>(a, (n - 1) * B, 0);
  for (int j = 1; j < n; ++j) fan_triangle<false>(a, (j - 1) * B, j * B);
  const int last = (n - 1) * B;
#pragma omp simd
  for (int b = 0; b < B; ++b) {
    a.gx[last + b] = a.px[b] + a.fx[b];
    a.gy[last + b] = a.py[b] + a.fy[b];
    a.gz[last + b] = a.pz[b] + a.fz[b];
    a.hx[b] = inverse_size * a.hx[b]; // the mean's share of each vertex
    a.hy[b] = inverse_size * a.hy[b];
    a.hz[b] = inverse_size * a.hz[b];
    a.area[b] = 0.5 * a.area[b];
    a.sx[b] = 0.5 * a.sx[b];
    a.sy[b] = 0.5 * a.sy[b];
    a.sz[b] = 0.5 * a.sz[b];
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

[[gnu::target("avx2")]] void fan_block_avx2(const BlockArgs a) { fan_block_body(a); }
void fan_block_portable(const BlockArgs a) { fan_block_body(a); }
[[gnu::target("avx2")]] void contribution_block_avx2(const ContributionArgs a) { contribution_block_body(a); }
void contribution_block_portable(const ContributionArgs a) { contribution_block_body(a); }

// Per-lane scratch slots: evaluate's sums, or add_gradient's coefficients.
enum Lane {
  kArea, kMeanX, kMeanY, kMeanZ, kSumX, kSumY, kSumZ, kMeanShareX, kMeanShareY, kMeanShareZ,
  kFirstX, kFirstY, kFirstZ, kGradient0X, kGradient0Y, kGradient0Z, kLastX, kLastY, kLastZ, kLaneSlots
};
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

void FanAreaBatch::evaluate(const Box &box, const double *x, double *area, Vec3 *mean, Vec3 *vector_area) const
{
  const bool avx2 = kernel_isa() == KernelIsa::Avx2;
  const std::array<double *, kLaneSlots> lane = lane_slots(lanes_);
  for (const Block &k : blocks_) {
    const int e = k.entry;
    const BlockArgs a{ImageWrap(box), x, block_node_.data() + e, k.size, k.count,
                      u_[0].data() + e, u_[1].data() + e, u_[2].data() + e, grad_[0].data() + e, grad_[1].data() + e, grad_[2].data() + e,
                      lane[kArea], lane[kMeanX], lane[kMeanY], lane[kMeanZ], lane[kSumX], lane[kSumY], lane[kSumZ],
                      lane[kMeanShareX], lane[kMeanShareY], lane[kMeanShareZ], lane[kFirstX], lane[kFirstY], lane[kFirstZ],
                      lane[kGradient0X], lane[kGradient0Y], lane[kGradient0Z], lane[kLastX], lane[kLastY], lane[kLastZ]};
    avx2 ? fan_block_avx2(a) : fan_block_portable(a);
    for (int b = 0; b < k.count; ++b) {
      const int p = k.first + b;
      area[p] = a.area[b];
      if (mean) mean[p] = {a.cx[b], a.cy[b], a.cz[b]};
      if (vector_area) vector_area[p] = {a.sx[b], a.sy[b], a.sz[b]};
    }
  }
}

void FanAreaBatch::area_gradient(Vec3 *grad) const
{
  for (std::size_t e = 0; e < loop_entry_.size(); ++e) grad[loop_entry_[e]] = {grad_[0][e], grad_[1][e], grad_[2][e]};
}

void FanAreaBatch::add_gradient(const double *sigma, const Vec3 *share, const Vec3 *w, double *g) const
{
  const bool avx2 = kernel_isa() == KernelIsa::Avx2;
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
