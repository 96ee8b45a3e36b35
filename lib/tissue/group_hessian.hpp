#pragma once
// The Hessian of one vertex-model part E = sum_j f(Q_j), where Q_j sums a fan quantity (polygon
// area, or outward volume contribution) over the polygons of group j (a cell or one exterior
// polygon) and f(Q) = k (Q - q0)^2 (quadratic penalty) or k Q (tension): the coupled node pairs
// and the exact f''(Q) grad Q grad Q^T + f'(Q) hess Q, emitted as dense blocks group by group.
#include <array>
#include <vector>

#include "core/box.hpp"
#include "energy/hessian_sink.hpp"
#include "tissue/cell_loops.hpp"

namespace sf {

enum class FanQuantity { Area, Volume };

struct GroupPenalty {
  double k = 0;
  double q0 = 0;
  bool quadratic = true;
  double value(double q) const { return quadratic ? k * (q - q0) * (q - q0) : k * q; }
  double first(double q) const { return quadratic ? 2.0 * k * (q - q0) : k; }
  double second() const { return quadratic ? 2.0 * k : 0.0; }
};

class GroupHessian {
public:
  // Throws InputError naming `term` if a polygon of `loops` has more than kMaxPolygonVertices
  // vertices.
  GroupHessian(const char *term, CellLoops loops, FanQuantity quantity, GroupPenalty penalty);
  void coupled_nodes(std::vector<std::array<int, 2>> &pairs) const;
  void add_hessian(const Box &box, const double *x, HessianSink &sink) const;

private:
  CellLoops loops_;
  FanQuantity quantity_;
  GroupPenalty penalty_;
  // Scratch, sized once for the largest group.
  mutable std::vector<Vec3> u_, gl_, face_grad_;
  mutable std::vector<double> group_hess_, face_hess_;
};

} // namespace sf
