#pragma once
// The vertex-model energy of the paper, one Term each (vertex v of the mesh is node
// node_offset + v):  K_V sum_j (V_j - V0)^2,  K_A sum_j (A_j - A0)^2 with A0 = s0 V0^(2/3),
// and Gamma sum over exterior polygons of A_alpha.
#include <cmath>
#include <memory>
#include <vector>

#include "tissue/area_sum_term.hpp"
#include "tissue/volume_sum_term.hpp"

namespace sf {

// The cell mechanics the three terms take (paper, Methods).
struct CellMechanics {
  double k_v = 10.0, k_a = 1.0, s0 = 5.0, gamma = 1.0, v0 = 1.0;
  double a0() const { return s0 * std::cbrt(v0 * v0); }
};

class CellVolumeTerm final : public VolumeSumTerm {
public:
  CellVolumeTerm(const VertexMesh &mesh, int node_offset, double k_v, double v0 = 1.0);
};

class CellAreaTerm final : public AreaSumTerm {
public:
  CellAreaTerm(const VertexMesh &mesh, int node_offset, double k_a, double s0, double v0 = 1.0);
};

class BoundaryTensionTerm final : public AreaSumTerm {
public:
  BoundaryTensionTerm(const VertexMesh &mesh, int node_offset, double gamma);
};

// Appends the vertex model's terms (group VertexModel) for the mesh: the one list that the
// standalone tissue and the composite both use.
void append_vertex_model_terms(std::vector<std::unique_ptr<Term>> &terms, const VertexMesh &mesh, int node_offset,
                               const CellMechanics &mechanics);

} // namespace sf
