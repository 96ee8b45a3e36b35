#pragma once
// The vertex model's terms: append_vertex_model_terms gives a scene the fused term
// (VertexModelTerm); the single-part terms below evaluate one part through the same code, for
// tests and diagnostics.
#include <memory>
#include <vector>

#include "tissue/vertex_model_term.hpp"

namespace sf {

class CellVolumeTerm final : public VertexModelTerm { // K_V sum_j (V_j - V0)^2
public:
  CellVolumeTerm(const VertexMesh &mesh, int node_offset, double k_v, double v0 = 1.0);
};

class CellAreaTerm final : public VertexModelTerm { // K_A sum_j (A_j - A0)^2
public:
  CellAreaTerm(const VertexMesh &mesh, int node_offset, double k_a, double s0, double v0 = 1.0);
};

class BoundaryTensionTerm final : public VertexModelTerm { // Gamma sum_alpha A_alpha
public:
  BoundaryTensionTerm(const VertexMesh &mesh, int node_offset, double gamma);
};

// Appends the vertex model (group VertexModel) for the mesh: the one list that the standalone
// tissue and the composite both use.
void append_vertex_model_terms(std::vector<std::unique_ptr<Term>> &terms, const VertexMesh &mesh, int node_offset,
                               const CellMechanics &mechanics);

} // namespace sf
