#pragma once
// Fan areas (fan_kernels.hpp) and their gradients for a whole polygon set at once, with each
// polygon's vertex mean and vector area: the hot path of the vertex model (VertexModelTerm). The per-triangle work (normal, its length, the two
// vertex gradients) runs over structure-of-arrays scratch, so that it vectorises; the sums
// over a polygon then run in loop order, as in fan_area, whose value it reproduces exactly.
#include <array>
#include <vector>

#include "core/box.hpp"
#include "core/vec3.hpp"

namespace sf {

class FanAreaBatch {
public:
  // Polygon p is the loop of nodes loop_nodes[loop_offsets[p] .. loop_offsets[p + 1]).
  FanAreaBatch(std::vector<int> loop_offsets, std::vector<int> loop_nodes);
  // Per-polygon results besides the area (positions relative to the polygon's first vertex).
  struct Moments {
    Vec3 *mean;        // per polygon: the vertex mean c_p
    Vec3 *vector_area; // per polygon: S_p = (1/2) sum of the fan triangles' normals
    Vec3 *unwrapped;   // per loop entry: the unwrapped vertex
  };
  // Positions x (flat, 3 per node; each polygon unwrapped around its first vertex). Writes
  // area[p] and grad[j], the gradient of its polygon's area with respect to loop entry j, and,
  // when `moments` is given, those too.
  void evaluate(const Box &box, const double *x, double *area, Vec3 *grad, const Moments *moments = nullptr) const;

private:
  // Polygons [first, last), whose loop entries fit the scratch (small enough to stay cached), with
  // their unwrapped vertices u (u[0]: the chunk's first loop entry).
  void evaluate_chunk(int first, int last, const Vec3 *u, double *area, Vec3 *grad, const Moments *moments) const;

  std::vector<int> offsets_, nodes_, chunks_; // chunk c: polygons [chunks_[c], chunks_[c + 1])
  std::vector<double> inverse_size_;          // per polygon: 1 / its vertex count
  mutable std::vector<Vec3> unwrapped_;          // one chunk's vertices (when the caller keeps none)
  // Per loop entry j of a chunk, i.e. per fan triangle (the entry before j in its loop, j): the
  // two arms from the vertex mean, the normal's length and the gradients at its first and
  // second vertex.
  mutable std::array<std::vector<double>, 3> arm_, previous_arm_, normal_, grad_first_, grad_second_;
  mutable std::vector<double> length_;
};

} // namespace sf
