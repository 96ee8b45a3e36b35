#pragma once
// Cell-by-cell observables of a vertex-model tissue (paper, Methods "Mechanical and structural
// observables", cellular analysis): volume, area, shape index, the cell stress tensor and its
// maximum shear stress, the shape tensor and its anisotropy, and layers by peeling.
//
// Cell stress (derivation in docs/design/tissue.md): cell j's energy E_j = K_V (V_j - V0)^2 +
// K_A (A_j - A0)^2 + Gamma (its exterior area) changes under a homogeneous deformation F of its
// vertices as dV = V tr(dF) and, for each planar fan triangle t of area A_t and unit normal n_t,
// dA_t = A_t (I - n_t n_t^T) : dF. Hence
//   V_j sigma_j = dE_j/dF = P_j V_j I + sum_t T_t A_t (I - n_t n_t^T),
//   P_j = 2 K_V (V_j - V0),  T_t = 2 K_A (A_j - A0) + Gamma [t on an exterior polygon],
// tension positive. Because polygon centres are vertex means (they move affinely), the sum over
// cells equals the virial sum_i x_i (x) dE/dx_i exactly (tested).
#include <array>
#include <vector>

#include "core/sym3.hpp"
#include "tissue/mesh_geometry.hpp"
#include "tissue/vertex_terms.hpp"

namespace sf {

// Stress tensor of cell c (tension positive); its volume and area are returned too.
Sym3 cell_stress(const MeshPositions &m, int c, const CellMechanics &mech, double *volume, double *area);
// tau_max = (sigma_max - sigma_min) / 2 from the principal stresses.
double maximum_shear_stress(const Sym3 &stress);

// Shape tensor of cell c: the second moment (1/N) sum_k d_k d_k^T of its N vertices and
// polygon centres, d_k measured from the mean of those points (the cell centre).
Sym3 cell_shape_tensor(const MeshPositions &m, int c);
// Delta = ([l3 - (l1 + l2)/2]^2 + 3 (l2 - l1)^2 / 4) / (l1 + l2 + l3)^2, 0 for an isotropic cell.
double shape_anisotropy(const Sym3 &shape);

// Layer of each cell: 1 for cells with an exterior polygon, then 1 + the layer of the
// outermost neighbour (cells sharing a polygon) once the shells outside are peeled off.
// Cells that no peeling reaches (no exterior at all, as in a periodic bulk) get 0.
std::vector<int> cell_layers(const VertexMesh &mesh);

struct CellTable {
  std::vector<double> volume, area, shape_index, pressure, tau_max, anisotropy;
  std::vector<Sym3> stress, shape;
  std::vector<int> layer;
};
CellTable measure_cells(const MeshPositions &m, const CellMechanics &mech);

} // namespace sf
