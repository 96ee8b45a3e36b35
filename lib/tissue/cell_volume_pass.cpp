// Compiled with -fno-trapping-math and -fopenmp-simd (CMakeLists.txt), as fan_area_batch.cpp: the
// minimum-image selects if-convert and the entry loop vectorises; no FMA on either path.
#include "tissue/cell_volume_pass.hpp"

#include "core/image_wrap.hpp"
#include "core/kernel_isa.hpp"

namespace sf {

namespace {

struct EntryArgs {
  ImageWrap w;
  const double *x, *mean, *vector_area, *sign; // mean, vector_area: flat, 3 per face
  const int *first_node, *reference_node, *face;
  int count;
  double *offset, *term; // offset: flat, 3 per entry
};

// Box::delta(r, x_first) + c_p, then s (o . S_p): the operations of the scalar loop, lane by lane.
[[gnu::always_inline]] inline void entry_body(const EntryArgs a)
{
#pragma omp simd
  for (int i = 0; i < a.count; ++i) {
    const int f = 3 * a.first_node[i], r = 3 * a.reference_node[i], p = 3 * a.face[i];
    const double ox = a.w.x(a.x[f] - a.x[r]) + a.mean[p];
    const double oy = a.w.y(a.x[f + 1] - a.x[r + 1]) + a.mean[p + 1];
    const double oz = a.w.z(a.x[f + 2] - a.x[r + 2]) + a.mean[p + 2];
    a.offset[3 * i] = ox, a.offset[3 * i + 1] = oy, a.offset[3 * i + 2] = oz;
    a.term[i] = a.sign[i] * (ox * a.vector_area[p] + oy * a.vector_area[p + 1] + oz * a.vector_area[p + 2]);
  }
}

[[gnu::target("avx2")]] void entry_avx2(const EntryArgs a) { entry_body(a); }
void entry_portable(const EntryArgs a) { entry_body(a); }

} // namespace

void cell_volume_terms(const Box &box, const double *x, const CellFaceEntries &entries, const Vec3 *mean,
                       const Vec3 *vector_area, Vec3 *offset, double *term)
{
  const EntryArgs a{ImageWrap(box), x, &mean[0].x, &vector_area[0].x, entries.sign.data(), entries.first_node.data(),
                    entries.reference_node.data(), entries.face.data(), static_cast<int>(entries.face.size()), &offset[0].x, term};
  avx2_kernels() ? entry_avx2(a) : entry_portable(a);
}

} // namespace sf
