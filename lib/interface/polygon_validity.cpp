#include "interface/polygon_validity.hpp"

namespace sf {

const char *polygon_defect_name(PolygonDefect d)
{
  switch (d) {
  case PolygonDefect::TooFewEdges: return "fewer than 3 edges";
  case PolygonDefect::SmallArea: return "area below the minimum";
  case PolygonDefect::ShortEdge: return "edge below the minimum";
  case PolygonDefect::LongEdge: return "edge above the maximum";
  case PolygonDefect::DegenerateTriangle: return "degenerate centre-edge triangle";
  default: return "valid";
  }
}

PolygonDefect polygon_defect(const MeshPositions &m, int p, const PolygonValidityRule &rule)
{
  const int n = m.mesh.polygon_size(p);
  if (n < 3) return PolygonDefect::TooFewEdges;
  if (polygon_area(m, p) < rule.min_area) return PolygonDefect::SmallArea;
  const int *loop = m.mesh.polygon_loop(p);
  const Vec3 first = load(m.x, m.node_offset + loop[0]);
  auto at = [&](int k) { return m.box.delta(first, load(m.x, m.node_offset + loop[k])); };
  const Vec3 centre = m.box.delta(first, polygon_centroid(m, p));
  PolygonDefect defect = PolygonDefect::None;
  for (int k = 0, i = n - 1; k < n; i = k++) {
    const Vec3 a = at(i), b = at(k);
    const double len = norm(b - a);
    if (len < rule.min_edge) return PolygonDefect::ShortEdge;
    if (len > rule.max_edge) return PolygonDefect::LongEdge;
    // Endpoint angles of the triangle (a, b, centre): cos = (b - a).(c - a) / (|b - a||c - a|).
    const double cos_a = dot(b - a, centre - a) / (len * norm(centre - a));
    const double cos_b = dot(a - b, centre - b) / (len * norm(centre - b));
    if (cos_a > rule.max_cos_angle || cos_b > rule.max_cos_angle) defect = PolygonDefect::DegenerateTriangle;
  }
  return defect;
}

} // namespace sf
