#include "tissue/fan_area_batch.hpp"

#include <algorithm>
#include <cmath>

#include "tissue/cell_loops.hpp"

namespace sf {

namespace {

// Triangle t has arms e1 = (e1x, e1y, e1z)[t] (first vertex) and e2 (second vertex) from the
// vertex mean: normal n = e1 x e2 (stored), h = n / (2 |n|) (0 for a degenerate triangle: a kink of the
// area, where 0 is a valid subgradient), gradients e2 x h (first vertex) and h x e1 (second).
// Cloned for AVX2 (no FMA, so every lane rounds exactly as the scalar code).
__attribute__((target_clones("avx2", "default"))) void
triangle_gradients(int count, const double *__restrict e1x, const double *__restrict e1y, const double *__restrict e1z,
                   const double *__restrict e2x, const double *__restrict e2y, const double *__restrict e2z,
                   double *__restrict length, double *__restrict nx_out, double *__restrict ny_out, double *__restrict nz_out,
                   double *__restrict g1x, double *__restrict g1y, double *__restrict g1z,
                   double *__restrict g2x, double *__restrict g2y, double *__restrict g2z)
{
  for (int t = 0; t < count; ++t) {
    const double nx = e1y[t] * e2z[t] - e1z[t] * e2y[t];
    const double ny = e1z[t] * e2x[t] - e1x[t] * e2z[t];
    const double nz = e1x[t] * e2y[t] - e1y[t] * e2x[t];
    const double len = std::sqrt(nx * nx + ny * ny + nz * nz);
    const bool flat = !(len > 0);
    const double q = 0.5 / (flat ? 1.0 : len); // always executed: a select, not a branch
    const double s = flat ? 0.0 : q;
    const double hx = s * nx, hy = s * ny, hz = s * nz;
    length[t] = len;
    nx_out[t] = nx;
    ny_out[t] = ny;
    nz_out[t] = nz;
    g1x[t] = e2y[t] * hz - e2z[t] * hy;
    g1y[t] = e2z[t] * hx - e2x[t] * hz;
    g1z[t] = e2x[t] * hy - e2y[t] * hx;
    g2x[t] = hy * e1z[t] - hz * e1y[t];
    g2y[t] = hz * e1x[t] - hx * e1z[t];
    g2z[t] = hx * e1y[t] - hy * e1x[t];
  }
}

} // namespace

// Loop entries per chunk: 19 doubles of scratch each (with the unwrapped vertices), 38 kB in all.
constexpr int kChunkEntries = 256;

FanAreaBatch::FanAreaBatch(std::vector<int> loop_offsets, std::vector<int> loop_nodes)
  : offsets_(std::move(loop_offsets)), nodes_(std::move(loop_nodes)), chunks_{0}
{
  const int polygons = static_cast<int>(offsets_.size()) - 1;
  int largest = 0;
  for (int p = 0; p < polygons; ++p) {
    if (offsets_[p + 1] - offsets_[chunks_.back()] > kChunkEntries && p > chunks_.back()) chunks_.push_back(p);
    largest = std::max(largest, offsets_[p + 1] - offsets_[chunks_.back()]);
  }
  chunks_.push_back(polygons);
  for (int p = 0; p < polygons; ++p) inverse_size_.push_back(1.0 / (offsets_[p + 1] - offsets_[p]));
  for (auto *v : {&arm_, &previous_arm_, &normal_, &grad_first_, &grad_second_})
    for (auto &c : *v) c.resize(largest);
  length_.resize(largest);
  unwrapped_.resize(largest);
}

void FanAreaBatch::evaluate(const Box &box, const double *x, double *area, Vec3 *grad, const Moments *moments) const
{
  for (std::size_t c = 0; c + 1 < chunks_.size(); ++c) {
    const int first = chunks_[c], last = chunks_[c + 1], base = offsets_[first];
    Vec3 *u = moments ? moments->unwrapped + base : unwrapped_.data();
    for (int p = first; p < last; ++p)
      unwrap_nodes(box, x, nodes_.data() + offsets_[p], offsets_[p + 1] - offsets_[p], u + offsets_[p] - base);
    evaluate_chunk(first, last, u, area, grad, moments);
  }
}

void FanAreaBatch::evaluate_chunk(int first, int last, const Vec3 *u, double *area, Vec3 *grad_all, const Moments *moments) const
{
  const int base = offsets_[first];
  Vec3 *grad = grad_all + base;
  double *ax = arm_[0].data(), *ay = arm_[1].data(), *az = arm_[2].data();
  double *px = previous_arm_[0].data(), *py = previous_arm_[1].data(), *pz = previous_arm_[2].data();
  for (int p = first; p < last; ++p) {
    const int begin = offsets_[p] - base, end = offsets_[p + 1] - base;
    Vec3 c;
    for (int j = begin; j < end; ++j) c += u[j];
    c = inverse_size_[p] * c;
    if (moments) moments->mean[p] = c;
    for (int j = begin; j < end; ++j) {
      ax[j] = u[j].x - c.x;
      ay[j] = u[j].y - c.y;
      az[j] = u[j].z - c.z;
    }
    for (int j = begin, i = end - 1; j < end; i = j++) {
      px[j] = ax[i];
      py[j] = ay[i];
      pz[j] = az[i];
    }
  }
  double *g1x = grad_first_[0].data(), *g1y = grad_first_[1].data(), *g1z = grad_first_[2].data();
  double *g2x = grad_second_[0].data(), *g2y = grad_second_[1].data(), *g2z = grad_second_[2].data();
  double *nx = normal_[0].data(), *ny = normal_[1].data(), *nz = normal_[2].data();
  triangle_gradients(offsets_[last] - base, px, py, pz, ax, ay, az, length_.data(), nx, ny, nz, g1x, g1y, g1z, g2x, g2y, g2z);
  for (int p = first; p < last; ++p) {
    const int begin = offsets_[p] - base, end = offsets_[p + 1] - base;
    double a = 0;
    Vec3 gc; // d area / d (vertex mean)
    for (int j = begin; j < end; ++j) {
      a += length_[j];
      gc -= Vec3{g1x[j] + g2x[j], g1y[j] + g2y[j], g1z[j] + g2z[j]};
    }
    const Vec3 share = inverse_size_[p] * gc;
    if (moments) {
      Vec3 s;
      for (int j = begin; j < end; ++j) s += Vec3{nx[j], ny[j], nz[j]};
      moments->vector_area[p] = 0.5 * s;
    }
    // Vertex j is the second vertex of triangle j and the first of triangle j + 1.
    for (int j = begin; j < end; ++j) {
      const int k = j + 1 < end ? j + 1 : begin;
      grad[j] = Vec3{g2x[j] + g1x[k], g2y[j] + g1y[k], g2z[j] + g1z[k]} + share;
    }
    area[p] = 0.5 * a;
  }
}

} // namespace sf
