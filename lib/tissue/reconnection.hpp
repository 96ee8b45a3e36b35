#pragma once
// Reconnection sweeps (docs/design/reconnections.md): H->I on every triangle with a side shorter
// than the threshold, then I->H on every shorter edge that is not a side of a triangle,
// shortest first, rescanning after each change. A short edge ending at a vertex with only two
// edges (left by the surface merge) has no reconnection pattern: that vertex is dissolved
// instead (removed from its loops). Each change is checked with VertexMesh::validate()
// (closed oriented cells with V - E + F = 2, no duplicate polygons or edges, no two cells
// sharing two polygons), restricted to the cells the change touched; an invalid result is rolled back to a bit-identical copy and counted
// as rejected, as is every pattern the moves do not handle. Nothing here throws or exits on an unexpected topology.
//
// Positions are 3 per vertex (vertex v at x[3v], node offset 0); after a sweep that changed
// the topology the caller rebuilds its Energy (terms and DofLayout) from the mesh and x.
#include <array>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "core/box.hpp"
#include "tissue/reconnection_pattern.hpp"

namespace sf {

struct ReconnectionSpec {
  double threshold = 0.02;        // edges, and triangles with a side, shorter than this reconnect
  double new_length_factor = 3.0; // new edges / triangle sides get factor * threshold (docs/design/reconnections.md: why 3)
  int max_per_sweep = 1000;       // guard against a sweep that never ends
  double new_length() const { return new_length_factor * threshold; }
};

struct ReconnectionCounts {
  long i_to_h = 0, h_to_i = 0;
  long rejected = 0;  // attempts not done (unhandled pattern or invalid result rolled back)
  long reversals = 0; // a change that breaks a contact the previous change on it made, or makes one it broke
  long dissolved = 0; // two-edge vertices at the end of a short edge removed (no reconnection)
};

struct RejectionReason {
  std::string reason;
  long count = 0;
  std::string example; // the first validation message, for rolled-back results
};

class Reconnector {
public:
  explicit Reconnector(ReconnectionSpec spec); // throws InputError for a bad spec
  // The check every changed mesh must pass (empty string: valid). By default
  // VertexMesh::validate_near() on the vertices of the change (validate() after a dissolve);
  // tests replace it to exercise the rollback.
  using MeshCheck = std::function<std::string(const VertexMesh &)>;
  void set_check(MeshCheck check) { check_ = std::move(check); }
  // One sweep; returns the number of reconnections done.
  int sweep(const Box &box, VertexMesh &mesh, std::vector<double> &x);

  const ReconnectionSpec &spec() const { return spec_; }
  const ReconnectionCounts &counts() const { return counts_; }
  // Continues the counters of a resumed run (the reversal memory starts empty).
  void restore_counts(const ReconnectionCounts &counts) { counts_ = counts; }
  const std::vector<RejectionReason> &rejections() const { return rejections_; }
  long rollback_copies() const { return copies_; }
  double copy_seconds() const { return copy_seconds_; }         // taking the rollback copies
  double validate_seconds() const { return validate_seconds_; } // validating the results

private:
  enum class Kind { HToI, IToH, Dissolve };
  struct Candidate {
    double length;
    Kind kind;
    std::array<int, 3> key; // sorted vertices (edges: {a, b, -1})
    int element;            // the triangle of an H->I, the two-edge vertex of a Dissolve
  };
  std::vector<Candidate> candidates(const Box &box, const VertexMesh &mesh, const std::vector<double> &x) const;
  // Returns true when the change was made and kept; `moved` gets a renamed vertex {old, new}.
  bool attempt(const Box &box, const Candidate &c, const VertexPolygons &vp, VertexMesh &mesh, std::vector<double> &x,
               std::array<int, 2> *moved);
  void reject(const std::string &reason, const std::string &example = {});
  void record(Kind kind, std::array<int, 2> cells);

  ReconnectionSpec spec_;
  MeshCheck check_; // empty: the default described at set_check
  ReconnectionCounts counts_;
  std::vector<RejectionReason> rejections_;
  std::map<std::array<int, 2>, Kind> last_change_; // by the contact made or broken (outside = -1)
  long copies_ = 0;
  double copy_seconds_ = 0, validate_seconds_ = 0;
};

} // namespace sf
