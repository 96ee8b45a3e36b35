#pragma once
// The composite scene (paper, Eq. total_mechanical_energy): the voided fiber network, a
// vertex-model spheroid in each cavity and the dynamic linkers between them. Scene nodes are
// the fiber nodes followed by the mesh vertices (vertex v is node vertex_offset() + v); the
// fixed fiber layers are the only fixed nodes. Reconnections change the number of vertices,
// so the Energy is rebuilt after every topology change (the fiber terms are kept).
#include <memory>

#include "interface/linker_renewal.hpp"
#include "scene/fiber_scene.hpp"
#include "tissue/vertex_mesh.hpp"

namespace sf {

struct SpheroidScene {
  FiberScene fibers;                     // network, cavities, fiber terms, the composite Energy
  VertexMesh mesh;
  CellMechanics mechanics;
  PolygonLinkerTerm *linkers = nullptr;  // owned by fibers.energy
  std::unique_ptr<LinkerRenewal> renewal;
  std::vector<std::uint8_t> fiber_used;  // fiber nodes that touch a bond

  int vertex_offset() const { return fibers.network.num_nodes(); }
  Energy &energy() { return *fibers.energy; }
  const Energy &energy() const { return *fibers.energy; }
  MeshPositions mesh_positions() const { return {mesh, fibers.network.box, fibers.energy->positions().data(), vertex_offset()}; }
  // The vertex part of the positions, 3 per vertex.
  std::vector<double> vertex_positions() const;
  // Replaces the mesh and its vertex positions (3 per vertex) and rebuilds the Energy; the
  // linkers then follow the new topology (follow_topology). Returns the linkers dropped.
  int replace_tissue(VertexMesh mesh, const std::vector<double> &vertex_positions);
  double vertex_model_energy() const;
};

// Builds realisation `seed` of a composite scene: the same network and cavities as the
// matched intact and voided scenes, a spheroid of radius R in each cavity (build_spheroid_tissue),
// and the initial force-free linkers assigned. `placeholder_tissue`: the caller replaces the
// tissue with a saved one (resume, -pretreated_from), so the spheroids' relaxations are skipped.
SpheroidScene build_spheroid_scene(const SceneSpec &spec, std::uint64_t seed, bool placeholder_tissue = false);

} // namespace sf
