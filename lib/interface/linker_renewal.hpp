#pragma once
// Geometry-driven renewal of the dynamic spheroid-matrix linkers (paper, Methods "Dynamic
// spheroid-fiber linkers"). A linker is removed only when its polygon is eliminated by a
// topology change (its id is gone, or it is no longer exterior) or becomes invalid
// (polygon_validity.hpp); the pairing then restores the target from the remaining eligible
// nodes and valid polygons (linker_assignment.hpp). New linkers are force free. The counter of
// new assignments is what A_L and chi_L are computed from.
#include <array>
#include <cstdint>
#include <vector>

#include "interface/linker_assignment.hpp"
#include "interface/polygon_linker_term.hpp"

namespace sf {

struct RenewalCounts {
  int vanished = 0; // polygon eliminated by a reconnection
  int invalid = 0;  // polygon failed a validity rule
  int added = 0;    // new node-polygon assignments
  std::array<int, kPolygonDefects> invalid_by_defect{}; // which rule (index: PolygonDefect)
  bool changed() const { return vanished + invalid + added > 0; }
};

class LinkerRenewal {
public:
  // `eligible`: candidate fiber nodes (scene indices below `num_fiber_nodes`); mesh vertex v is
  // scene node `node_offset` + v. Throws InputError for a negative target.
  LinkerRenewal(std::vector<int> eligible, int num_fiber_nodes, int target, AssignmentRule rule);

  // After a reconnection sweep changed `m.mesh`: drops the linkers whose polygon is gone and
  // points the others at their polygon's current index and vertex loop.
  int follow_topology(const MeshPositions &m, PolygonLinkerTerm &term) const;
  // Validity check of every linker's polygon, then pairing toward the target.
  RenewalCounts renew(const MeshPositions &m, PolygonLinkerTerm &term);

  const std::vector<int> &eligible() const { return eligible_; }
  int target() const { return target_; }
  const AssignmentRule &rule() const { return rule_; }

private:
  std::vector<int> eligible_;
  int num_fiber_nodes_;
  int target_;
  AssignmentRule rule_;
};

// The scene nodes of polygon p's loop.
std::vector<int> polygon_nodes(const MeshPositions &m, int p);

} // namespace sf
