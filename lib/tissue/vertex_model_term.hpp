#pragma once
// The vertex-model energy of the paper as one fused term (vertex v of the mesh is node
// node_offset + v):  K_V sum_j (V_j - V0)^2 + K_A sum_j (A_j - A0)^2 + Gamma sum_alpha A_alpha,
// with A0 = s0 V0^(2/3) and alpha the exterior polygons. Energy and gradient visit every polygon
// once: one unwrap, its fan area and area gradient, its vertex mean c_p and vector area S_p (all
// in one FanAreaBatch pass); then the cell sums; then one scatter per loop entry with the
// coefficients of all three parts. V_j = (1/3) sum_p s_p (c_p - r_j) . S_p, r_j the cell's reference vertex (the
// derivation is in docs/design/tissue.md). The Hessian is each part's exact one (GroupHessian).
#include <cmath>
#include <string>
#include <vector>

#include "energy/term.hpp"
#include "tissue/fan_area_batch.hpp"
#include "tissue/group_hessian.hpp"

namespace sf {

// The cell mechanics of the paper (Methods).
struct CellMechanics {
  double k_v = 10.0, k_a = 1.0, s0 = 5.0, gamma = 1.0, v0 = 1.0;
  double a0() const { return s0 * std::cbrt(v0 * v0); }
};

// Which parts a term sums; the single-part terms exist for tests and diagnostics.
struct VertexModelParts {
  bool volume = true, area = true, tension = true;
};

// The parts' energies, in the order volume, area, tension.
struct VertexModelEnergies {
  double volume = 0, area = 0, tension = 0;
  double total() const { return volume + area + tension; }
};

class VertexModelTerm : public Term {
public:
  // Throws InputError naming the parameter if a modulus is negative, s0 or V0 not positive, or
  // a polygon too large. Named "VertexModel" with every part, otherwise after its one part.
  VertexModelTerm(const VertexMesh &mesh, int node_offset, const CellMechanics &mechanics, VertexModelParts parts = {});

  std::string_view name() const override { return name_; }
  TermGroup group() const override { return TermGroup::VertexModel; }
  double energy(const Box &box, const double *x) const override { return sweep(box, x, nullptr).total(); }
  double energy_gradient(const Box &box, const double *x, double *g) const override { return sweep(box, x, g).total(); }
  void coupled_nodes(std::vector<std::array<int, 2>> &pairs) const override;
  void add_hessian(const Box &box, const double *x, HessianSink &sink) const override;
  void part_energies(const Box &box, const double *x, std::vector<PartEnergy> &parts) const override;

private:
  // The parts' energies; adds the gradient to g unless it is null.
  VertexModelEnergies sweep(const Box &box, const double *x, double *g) const;

  std::string name_;
  VertexModelParts parts_;
  GroupPenalty volume_penalty_, area_penalty_, tension_penalty_;
  std::vector<int> exterior_;  // the exterior polygons (before polygons_, which fills it)
  PolygonGroups polygons_;     // every polygon of the mesh, by vertex count; one group per cell
  FanAreaBatch::Sides sides_;  // each cell entry as a side of its polygon
  std::vector<double> volume_share_; // per polygon: 1 / (3 n), n its vertex count
  FanAreaBatch batch_;
  const std::vector<GroupHessian> &hessians() const; // one per part, built on first use
  VertexMesh mesh_;                                  // the topology the Hessians are built from
  int node_offset_;
  mutable std::vector<GroupHessian> hessians_;
  // Per polygon: area, vertex mean, vector area, and the gradient coefficients: sigma_area =
  // the summed f'(A), sigma_volume = sum s f'(V), weight = sum s f'(V) (c_p - r_j) (then / 6),
  // share = sigma_volume S_p / (3 n).
  mutable std::vector<double> area_, sigma_area_, sigma_volume_;
  mutable std::vector<Vec3> mean_, vector_area_, weight_, share_;
  mutable std::vector<Vec3> offsets_;    // per cell entry (then the spare slots): c_p - r_j
  mutable std::vector<double> volume_terms_; // per cell entry (then the spare slots): s (c_p - r_j) . S_p
};

} // namespace sf
