#pragma once
// The vertex-model energy of the paper, one Term each (vertex v of the mesh is node
// node_offset + v):  K_V sum_j (V_j - V0)^2,  K_A sum_j (A_j - A0)^2 with A0 = s0 V0^(2/3),
// and Gamma sum over exterior polygons of A_alpha.
#include "tissue/area_sum_term.hpp"
#include "tissue/volume_sum_term.hpp"

namespace sf {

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

} // namespace sf
