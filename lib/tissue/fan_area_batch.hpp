#pragma once
// Fan areas (fan_kernels.hpp) and their gradients for a whole polygon set at once, with each
// polygon's vertex mean and vector area: the hot path of the vertex model (VertexModelTerm).
// Polygons with the same vertex count are taken in blocks, one polygon per SIMD lane, over
// structure-of-arrays scratch; each lane runs fan_area's operations in its order, so every value
// is the per-polygon kernel's bit for bit, on every instruction set (core/kernel_isa.hpp).
#include <array>
#include <vector>

#include "core/box.hpp"
#include "core/vec3.hpp"

namespace sf {

class FanAreaBatch {
public:
  // The cells a polygon bounds, for the cell volumes: side k (< 2) of polygon p lies in the cell
  // whose reference node is reference[k][p], with sign[k][p], and its results go to cell entry
  // slot[k][p]. A polygon of one cell gives its second side a slot of its own that nothing reads.
  struct Sides {
    std::array<std::vector<int>, 2> reference, slot;
    std::array<std::vector<double>, 2> sign;
  };

  // Polygon p is the loop of nodes loop_nodes[loop_offsets[p] .. loop_offsets[p + 1]); the
  // polygons come in non-decreasing vertex count (by_vertex_count, cell_loops.hpp), so that a
  // block is a range of them. Throws std::logic_error otherwise.
  FanAreaBatch(const std::vector<int> &loop_offsets, const std::vector<int> &loop_nodes);
  // Positions x (flat, 3 per node; each polygon unwrapped around its first vertex). Writes
  // area[p] and, where given, the vertex mean c_p and the vector area S_p = (1/2) sum of the fan
  // triangles' normals; with `sides`, each side's offset o = c_p - r (minimum image, r its
  // cell's reference node) and volume term s o . S_p at its slot. Keeps the unwrapped vertices u
  // and the area gradients for the two below.
  void evaluate(const Box &box, const double *x, double *area, Vec3 *mean = nullptr, Vec3 *vector_area = nullptr,
                const Sides *sides = nullptr, Vec3 *offset = nullptr, double *term = nullptr) const;
  // grad[j]: the gradient of its polygon's area with respect to loop entry j (last evaluate).
  void area_gradient(Vec3 *grad) const;
  // Adds to g, for loop entry k of polygon p (of n entries), sigma[p] dA_p/du_k + share[p] +
  // (u_{k+1 mod n} - u_{k-1 mod n}) x w[p] (last evaluate), block by block.
  void add_gradient(const double *sigma, const Vec3 *share, const Vec3 *w, double *g) const;

private:
  // `count` polygons of `size` vertices, [first .. first + count); their entries are
  // [entry, entry + size * count) of the block arrays, vertex-major: vertex j of lane b at
  // entry + j * count + b.
  struct Block {
    int size, count, first, entry;
  };

  std::vector<Block> blocks_;
  std::vector<int> block_node_;    // per block entry: its node
  std::vector<int> loop_entry_;    // per block entry: its loop entry
  // Per block entry, from the last evaluate: the unwrapped vertex and the area gradient.
  mutable std::array<std::vector<double>, 3> u_, grad_;
  // One block's scratch: per entry add_gradient's contributions, per lane the polygon's sums and
  // coefficients.
  mutable std::array<std::vector<double>, 3> contribution_;
  mutable std::vector<double> lanes_;
};

} // namespace sf
