#include "tissue/vertex_model_term.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace sf {

namespace {

// Returns `value` when it is >= 0 (or > 0 when `positive`), otherwise throws naming it.
double checked(const char *part, const char *parameter, double value, bool positive = false)
{
  if (positive ? !(value > 0) : !(value >= 0))
    throw InputError(std::string(part) + ": " + parameter + " = " + std::to_string(value) + " must be " +
                     (positive ? "positive" : "non-negative"));
  return value;
}

std::string term_name(VertexModelParts p)
{
  if (p.volume && p.area && p.tension) return "VertexModel";
  if (p.volume + p.area + p.tension != 1) throw InputError("VertexModel: a term sums one part or all three");
  return p.volume ? "CellVolume" : (p.area ? "CellArea" : "BoundaryTension");
}

// Every polygon of the mesh, renumbered by vertex count for the batch; `exterior` gets the
// exterior ones in mesh order under their new numbers.
PolygonGroups batch_polygons(const VertexMesh &mesh, int node_offset, std::vector<int> &exterior)
{
  std::vector<int> renumbered;
  PolygonGroups sorted = by_vertex_count(cell_polygon_groups(mesh, node_offset), renumbered);
  for (int p = 0; p < mesh.num_polygons(); ++p)
    if (mesh.exterior[p]) exterior.push_back(renumbered[p]);
  return sorted;
}

// Each cell entry as a side of its polygon (FanAreaBatch::Sides); a polygon of one cell has its
// second side in the spare slot faces + p.
FanAreaBatch::Sides cell_sides(const PolygonGroups &P)
{
  const int np = P.num_polygons(), entries = static_cast<int>(P.faces.size());
  FanAreaBatch::Sides sides;
  for (int k = 0; k < 2; ++k) {
    sides.reference[k].assign(np, -1);
    sides.slot[k].assign(np, -1);
    sides.sign[k].assign(np, 0.0);
  }
  for (int j = 0; j < P.num_groups(); ++j) {
    const int reference = P.loop_nodes[P.loop_offsets[P.faces[P.group_offsets[j]]]];
    for (int i = P.group_offsets[j]; i < P.group_offsets[j + 1]; ++i) {
      const int p = P.faces[i], k = sides.reference[0][p] < 0 ? 0 : 1;
      sides.reference[k][p] = reference, sides.slot[k][p] = i, sides.sign[k][p] = P.signs[i];
    }
  }
  for (int p = 0; p < np; ++p)
    for (int k = 0; k < 2; ++k)
      if (sides.reference[k][p] < 0) sides.reference[k][p] = P.loop_nodes[P.loop_offsets[p]], sides.slot[k][p] = entries + p;
  return sides;
}

} // namespace

VertexModelTerm::VertexModelTerm(const VertexMesh &mesh, int node_offset, const CellMechanics &m, VertexModelParts parts)
  : name_(term_name(parts)), parts_(parts), polygons_(batch_polygons(mesh, node_offset, exterior_)),
    batch_(polygons_.loop_offsets, polygons_.loop_nodes), mesh_(mesh), node_offset_(node_offset)
{
  // Every parameter is checked, so that a bad one is refused whichever parts a run uses.
  const double k_v = checked("CellVolume", "K_V", m.k_v), v0 = checked("CellVolume", "V0", m.v0, true);
  const double k_a = checked("CellArea", "K_A", m.k_a), s0 = checked("CellArea", "s0", m.s0, true);
  const double gamma = checked("BoundaryTension", "Gamma", m.gamma);
  volume_penalty_ = {parts.volume ? k_v : 0.0, v0, true};
  area_penalty_ = {parts.area ? k_a : 0.0, s0 * std::cbrt(v0 * v0), true};
  tension_penalty_ = {parts.tension ? gamma : 0.0, 0.0, false};
  const PolygonGroups &P = polygons_;
  sides_ = cell_sides(P);
  const std::size_t polygons = P.num_polygons();
  for (auto *v : {&area_, &sigma_area_, &sigma_volume_}) v->resize(polygons);
  for (auto *v : {&mean_, &vector_area_, &weight_, &share_}) v->resize(polygons);
  for (int p = 0; p < P.num_polygons(); ++p) volume_share_.push_back(1.0 / (3.0 * (P.loop_offsets[p + 1] - P.loop_offsets[p])));
  offsets_.resize(P.faces.size() + polygons); // the spare slots after the cell entries
  volume_terms_.resize(P.faces.size() + polygons);
}

// Built on first use: a FIRE or overdamped run never asks for the Hessian, and a reconnection
// rebuilds the term, so most terms never need it.
const std::vector<GroupHessian> &VertexModelTerm::hessians() const
{
  if (!hessians_.empty()) return hessians_; // a term has at least one part
  // The volume and area parts share the cells' loops.
  const CellLoops cells = parts_.volume || parts_.area ? cell_loops(mesh_, node_offset_) : CellLoops{};
  if (parts_.volume) hessians_.emplace_back("CellVolume", cells, FanQuantity::Volume, volume_penalty_);
  if (parts_.area) hessians_.emplace_back("CellArea", cells, FanQuantity::Area, area_penalty_);
  if (parts_.tension) hessians_.emplace_back("BoundaryTension", exterior_loops(mesh_, node_offset_), FanQuantity::Area, tension_penalty_);
  return hessians_;
}

void VertexModelTerm::coupled_nodes(std::vector<std::array<int, 2>> &pairs) const
{
  for (const GroupHessian &h : hessians()) h.coupled_nodes(pairs);
}

void VertexModelTerm::add_hessian(const Box &box, const double *x, HessianSink &sink) const
{
  for (const GroupHessian &h : hessians()) h.add_hessian(box, x, sink);
}

void VertexModelTerm::part_energies(const Box &box, const double *x, std::vector<PartEnergy> &parts) const
{
  const VertexModelEnergies e = sweep(box, x, nullptr);
  if (parts_.volume) parts.push_back({"CellVolume", e.volume});
  if (parts_.area) parts.push_back({"CellArea", e.area});
  if (parts_.tension) parts.push_back({"BoundaryTension", e.tension});
}

// dV_j/du_k for vertex k of polygon p (sign s): (s/3) [S_p / n + (u_k+1 - u_k-1) x (c_p - r_j) / 2]
// (dV_j/dr_j = -(1/3) sum_p s_p S_p = 0 for a closed cell), so that one scatter per loop entry
// (FanAreaBatch::add_gradient) carries sigma_area dA_p/du_k + sigma_volume S_p / (3 n) +
// (u_k+1 - u_k-1) x weight / 6.
VertexModelEnergies VertexModelTerm::sweep(const Box &box, const double *__restrict x, double *__restrict g) const
{
  const PolygonGroups &P = polygons_;
  batch_.evaluate(box, x, area_.data(), mean_.data(), vector_area_.data(), parts_.volume ? &sides_ : nullptr, offsets_.data(),
                  volume_terms_.data());
  const bool gradient = g != nullptr;
  if (gradient) {
    std::fill(sigma_area_.begin(), sigma_area_.end(), 0.0);
    std::fill(sigma_volume_.begin(), sigma_volume_.end(), 0.0);
    std::fill(weight_.begin(), weight_.end(), Vec3{});
  }
  VertexModelEnergies e;
  for (int j = 0; j < P.num_groups(); ++j) {
    const int first = P.group_offsets[j], last = P.group_offsets[j + 1];
    if (parts_.area) {
      double a = 0;
      for (int i = first; i < last; ++i) a += area_[P.faces[i]];
      e.area += area_penalty_.value(a);
      if (gradient) {
        const double d = area_penalty_.first(a);
        for (int i = first; i < last; ++i) sigma_area_[P.faces[i]] += d;
      }
    }
    if (parts_.volume) {
      double v = 0;
      for (int i = first; i < last; ++i) v += volume_terms_[i];
      v /= 3.0;
      e.volume += volume_penalty_.value(v);
      if (gradient) {
        const double d = volume_penalty_.first(v);
        for (int i = first; i < last; ++i) {
          const int p = P.faces[i];
          const double w = P.signs[i] * d;
          sigma_volume_[p] += w;
          weight_[p] += w * offsets_[i];
        }
      }
    }
  }
  if (parts_.tension)
    for (int p : exterior_) {
      e.tension += tension_penalty_.value(area_[p]);
      if (gradient) sigma_area_[p] += tension_penalty_.first(area_[p]);
    }
  if (!gradient) return e;
  for (int p = 0; p < P.num_polygons(); ++p) {
    share_[p] = (sigma_volume_[p] * volume_share_[p]) * vector_area_[p];
    weight_[p] = (1.0 / 6.0) * weight_[p];
  }
  batch_.add_gradient(sigma_area_.data(), share_.data(), weight_.data(), g);
  return e;
}

} // namespace sf
