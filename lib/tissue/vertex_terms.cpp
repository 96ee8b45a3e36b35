#include "tissue/vertex_terms.hpp"

#include <cmath>

#include "core/error.hpp"

namespace sf {

namespace {

// Returns `value` when it is >= 0 (or > 0 when `positive`), otherwise throws naming it.
double checked(const char *term, const char *parameter, double value, bool positive = false)
{
  if (positive ? !(value > 0) : !(value >= 0))
    throw InputError(std::string(term) + ": " + parameter + " = " + std::to_string(value) + " must be " +
                     (positive ? "positive" : "non-negative"));
  return value;
}

} // namespace

CellVolumeTerm::CellVolumeTerm(const VertexMesh &mesh, int node_offset, double k_v, double v0)
  : VolumeSumTerm("CellVolume", cell_loops(mesh, node_offset), cell_polygon_groups(mesh, node_offset),
               {checked("CellVolume", "K_V", k_v), checked("CellVolume", "V0", v0, true), true})
{
}

CellAreaTerm::CellAreaTerm(const VertexMesh &mesh, int node_offset, double k_a, double s0, double v0)
  : AreaSumTerm("CellArea", cell_loops(mesh, node_offset), cell_polygon_groups(mesh, node_offset),
               {checked("CellArea", "K_A", k_a),
                checked("CellArea", "s0", s0, true) * std::cbrt(checked("CellArea", "V0", v0, true) * v0), true})
{
}

BoundaryTensionTerm::BoundaryTensionTerm(const VertexMesh &mesh, int node_offset, double gamma)
  : AreaSumTerm("BoundaryTension", exterior_loops(mesh, node_offset), exterior_polygon_groups(mesh, node_offset),
               {checked("BoundaryTension", "Gamma", gamma), 0.0, false})
{
}

void append_vertex_model_terms(std::vector<std::unique_ptr<Term>> &terms, const VertexMesh &mesh, int node_offset,
                               const CellMechanics &m)
{
  terms.push_back(std::make_unique<CellVolumeTerm>(mesh, node_offset, m.k_v, m.v0));
  terms.push_back(std::make_unique<CellAreaTerm>(mesh, node_offset, m.k_a, m.s0, m.v0));
  terms.push_back(std::make_unique<BoundaryTensionTerm>(mesh, node_offset, m.gamma));
}

} // namespace sf
