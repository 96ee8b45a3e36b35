#pragma once
// The per-entry half of the cell volumes V_j = (1/3) sum_p s_p (c_p - r_j) . S_p, vectorised over
// every (cell, face) entry at once: the offset o_i = c_p - r_j of face p's vertex mean from cell
// j's reference vertex (minimum image) and the term t_i = s_i o_i . S_p. The cell sums stay with
// the caller (VertexModelTerm), in entry order, so the volumes are the entry-by-entry loop's bit
// for bit on either instruction set.
#include <vector>

#include "core/box.hpp"
#include "core/vec3.hpp"

namespace sf {

// Per entry: the nodes whose difference is the offset's minimum-image part (face p's first
// vertex, the unwrapping origin of c_p, and the cell's reference vertex), the face and its sign.
struct CellFaceEntries {
  std::vector<int> first_node, reference_node, face;
  std::vector<double> sign;
};

// offset[i] = o_i and term[i] = t_i, given the faces' vertex means and vector areas.
void cell_volume_terms(const Box &box, const double *x, const CellFaceEntries &entries, const Vec3 *mean,
                       const Vec3 *vector_area, Vec3 *offset, double *term);

} // namespace sf
