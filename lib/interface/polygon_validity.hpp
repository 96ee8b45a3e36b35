#pragma once
// Whether an exterior polygon can carry a linker (paper, Methods "Dynamic spheroid-fiber
// linkers"): at least 3 edges, area >= 0.1, every edge in [0.02, 1.5], and no centre-edge
// triangle with an endpoint angle below arccos(0.999) (a nearly degenerate fan triangle).
#include "tissue/mesh_geometry.hpp"

namespace sf {

struct PolygonValidityRule {
  double min_area = 0.1;
  double min_edge = 0.02;
  double max_edge = 1.5;
  double max_cos_angle = 0.999;
};

enum class PolygonDefect { None, TooFewEdges, SmallArea, ShortEdge, LongEdge, DegenerateTriangle };
constexpr int kPolygonDefects = 6;
const char *polygon_defect_name(PolygonDefect d);

// The first rule polygon p breaks, in the order listed above, or None.
PolygonDefect polygon_defect(const MeshPositions &m, int p, const PolygonValidityRule &rule);

} // namespace sf
