#include "tissue/vertex_terms.hpp"

namespace sf {

CellVolumeTerm::CellVolumeTerm(const VertexMesh &mesh, int node_offset, double k_v, double v0)
  : VertexModelTerm(mesh, node_offset, {.k_v = k_v, .v0 = v0}, {.volume = true, .area = false, .tension = false})
{
}

CellAreaTerm::CellAreaTerm(const VertexMesh &mesh, int node_offset, double k_a, double s0, double v0)
  : VertexModelTerm(mesh, node_offset, {.k_a = k_a, .s0 = s0, .v0 = v0}, {.volume = false, .area = true, .tension = false})
{
}

BoundaryTensionTerm::BoundaryTensionTerm(const VertexMesh &mesh, int node_offset, double gamma)
  : VertexModelTerm(mesh, node_offset, {.gamma = gamma}, {.volume = false, .area = false, .tension = true})
{
}

void append_vertex_model_terms(std::vector<std::unique_ptr<Term>> &terms, const VertexMesh &mesh, int node_offset,
                               const CellMechanics &m)
{
  terms.push_back(std::make_unique<VertexModelTerm>(mesh, node_offset, m));
}

} // namespace sf
