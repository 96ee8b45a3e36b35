#pragma once
// Spheroids cut from a bulk Poisson-Voronoi tissue (seed density 1/V0 = 1): for each spheroid,
// random seeds fill a cube reaching `margin` beyond its radius, CGAL's 3D Delaunay triangulation
// gives the Voronoi dual, and the cells whose seed lies within R of the centre are kept. All
// spheroids go into one mesh; recipe in docs/design/tissue.md.
#include <cstdint>
#include <vector>

#include "core/box.hpp"
#include "tissue/vertex_mesh.hpp"

namespace sf {

struct SpheroidPlacement {
  Vec3 centre;
  double radius = 0;
};

struct VoronoiTissue {
  VertexMesh mesh;                // incidence built, validated
  std::vector<double> positions;  // 3 per mesh vertex (unwrapped, around each centre)
  std::vector<int> cell_spheroid; // index of the placement each cell belongs to
  std::vector<Vec3> cell_seeds;   // the Voronoi seed of each cell
};

// Throws InputError for a non-positive radius, a margin below 3, overlapping spheroids
// (minimum image in x, y) or a kept cell that touches the triangulation's convex hull.
VoronoiTissue build_voronoi_tissue(const Box &box, const std::vector<SpheroidPlacement> &spheroids, std::uint64_t seed,
                                   double margin = 3.0);

// A bulk tissue periodic in x, y and z (box.periodic_z, side L >= 5): round(L^3) seeds at density 1
// in [-L/2, L/2)^3; every seed is a cell and every polygon is interior. Positions are the
// circumcentres, not wrapped into the box (geometry uses Box::delta, so every cell must stay
// shorter than L/2: a box in which a generated cell is not is an InputError).
VoronoiTissue build_periodic_bulk_tissue(const Box &box, std::uint64_t seed);

// Mean number of faces of the unrelaxed bulk Voronoi cells: seeds at density 1 in a cube of
// side `side`, averaged over the cells whose seed is at least `margin` from the cube's faces
// (Poisson-Voronoi: 15.54).
double bulk_faces_per_cell(std::uint64_t seed, double side, double margin = 3.0);

} // namespace sf
