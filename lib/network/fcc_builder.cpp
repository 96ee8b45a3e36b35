#include "network/fcc_builder.hpp"

#include <cmath>
#include <string>

#include "core/error.hpp"
#include "core/rng.hpp"

namespace sf {

const char *construction_name(FiberConstruction c)
{
  switch (c) {
  case FiberConstruction::CutEveryFiber: return "cut_every_fiber";
  case FiberConstruction::LoopCut: return "loop_cut";
  default: return "literal";
  }
}

namespace {

// The lattice's sites and their neighbours along the six axes. A slot 6 * site + axis names
// the bond from a site in the +axis direction.
struct Lattice {
  int n = 0;                             // sites per axis
  std::vector<int> site_of;              // (u, v, w) -> site, -1 for a non-site
  std::vector<std::array<int, 3>> sites; // u + v + w even

  // The next site along an axis (dir = +-1), wrapping x and y; z wraps only when asked
  // (the authors' fully periodic lattice), otherwise -1 beyond a fixed layer.
  int neighbour(std::size_t s, int axis, int dir, bool wrap_z = false) const
  {
    int w = sites[s][2] + dir * kFccAxes[axis][2];
    if (w < 0 || w >= n) {
      if (!wrap_z) return -1;
      w = (w + n) % n;
    }
    const int u = (sites[s][0] + dir * kFccAxes[axis][0] + n) % n;
    const int v = (sites[s][1] + dir * kFccAxes[axis][1] + n) % n;
    return site_of[(w * n + v) * n + u];
  }
};

// Removes one bond, chosen uniformly among the bond slots of the line, from every lattice line:
// the lines along an axis with a z component run from the bottom layer to the top one; the
// lines in the xy plane close around the periodic box.
void cut_every_fiber(const Lattice &lat, Rng &rng, std::vector<std::uint8_t> &kept)
{
  const std::size_t num_sites = lat.sites.size();
  std::vector<std::uint8_t> visited(6 * num_sites, 0);
  std::vector<std::size_t> slots;
  for (int a = 0; a < 6; ++a)
    for (std::size_t start = 0; start < num_sites; ++start) {
      if (visited[6 * start + a] || (kFccAxes[a][2] != 0 && lat.neighbour(start, a, -1) >= 0)) continue; // not a line's first site
      slots.clear();
      for (int s = static_cast<int>(start); s >= 0 && !visited[6 * s + a]; s = lat.neighbour(s, a, +1)) {
        visited[6 * s + a] = 1;
        if (lat.neighbour(s, a, +1) >= 0) slots.push_back(6 * s + a);
      }
      if (!slots.empty()) kept[slots[rng.below(slots.size())]] = 0;
    }
}

// The authors' loop cut. In the lattice periodic in z as well, every line is a closed loop of
// n bonds; the bonds across the z boundary (absent from the slab) are diluted here, from
// their own stream. A line whose every bond survived and that meets no hole has no end: one
// of its bonds, uniform along it, is removed (a removed boundary bond leaves the slab as it
// was). Returns the number of loops cut.
int cut_closed_loops(const Lattice &lat, double p, std::uint64_t seed, const std::function<bool(std::size_t)> &in_hole,
                     std::vector<std::uint8_t> &kept)
{
  const std::size_t num_sites = lat.sites.size();
  Rng rng = make_rng(seed, Stream::NetworkLoops);
  std::vector<std::uint8_t> boundary_kept(6 * num_sites, 0);
  for (std::size_t s = 0; s < num_sites; ++s)
    for (int a = 0; a < 6; ++a)
      if (lat.neighbour(s, a, +1) < 0) boundary_kept[6 * s + a] = rng.bernoulli(p);

  std::vector<std::uint8_t> visited(6 * num_sites, 0);
  std::vector<std::size_t> slots;
  int cut = 0;
  for (int a = 0; a < 6; ++a)
    for (std::size_t start = 0; start < num_sites; ++start) {
      if (visited[6 * start + a]) continue;
      slots.clear();
      bool closed = true;
      for (int s = static_cast<int>(start); !visited[6 * s + a]; s = lat.neighbour(s, a, +1, true)) {
        visited[6 * s + a] = 1;
        const std::size_t slot = 6 * s + a;
        closed = closed && (lat.neighbour(s, a, +1) >= 0 ? kept[slot] : boundary_kept[slot]) && !(in_hole && in_hole(s));
        slots.push_back(slot);
      }
      // Drawn for every line, so that which lines are closed never shifts another line's draw.
      const std::size_t chosen = slots[rng.below(slots.size())];
      if (!closed) continue;
      kept[chosen] = 0; // a boundary slot's flag is never read
      ++cut;
    }
  return cut;
}

} // namespace

FiberNetwork build_fcc_network(const FccParams &params)
{
  if (!(params.p > 0.0 && params.p <= 1.0))
    throw InputError("bond retention probability p = " + std::to_string(params.p) + " is outside (0, 1]");
  const int n = static_cast<int>(std::lround(params.L / 2.0)); // sites per axis
  if (std::fabs(params.L - 2.0 * n) > 1e-12 || n % 2 != 0 || n < 4)
    throw InputError("box side L = " + std::to_string(params.L) + " must be a multiple of 4 and at least 8");

  FiberNetwork net;
  net.box.L = params.L;
  net.box.H = params.L - 2.0;
  const double top = 0.5 * net.box.H;

  Lattice lat;
  lat.n = n;
  lat.site_of.assign(n * n * n, -1);
  for (int w = 0; w < n; ++w)
    for (int v = 0; v < n; ++v)
      for (int u = 0; u < n; ++u)
        if ((u + v + w) % 2 == 0) {
          lat.site_of[(w * n + v) * n + u] = static_cast<int>(lat.sites.size());
          lat.sites.push_back({u, v, w});
        }
  const std::size_t num_sites = lat.sites.size();
  auto site_position = [&](std::size_t s) {
    return Vec3{2.0 * lat.sites[s][0] - (n - 1), 2.0 * lat.sites[s][1] - (n - 1), 2.0 * lat.sites[s][2] - (n - 1)};
  };

  Rng rng = make_rng(params.seed, Stream::Network);
  // node_of[6 * site + axis]: the phantom node at that site carrying that axis.
  std::vector<int> node_of(6 * num_sites);
  for (std::size_t s = 0; s < num_sites; ++s) {
    int axes[6] = {0, 1, 2, 3, 4, 5};
    rng.shuffle(axes, 6);
    const Vec3 r = site_position(s);
    for (int pair = 0; pair < 3; ++pair) {
      const int node = net.num_nodes();
      net.position.push_back(r);
      net.fixed.push_back(std::fabs(std::fabs(r.z) - top) < 1e-9);
      net.cavity_boundary.push_back(0);
      node_of[6 * s + axes[2 * pair]] = node;
      node_of[6 * s + axes[2 * pair + 1]] = node;
    }
  }

  // kept[6 * site + axis]: the bond from this site in +axis direction survived dilution.
  std::vector<std::uint8_t> kept(6 * num_sites, 0);
  int lattice_bonds = 0;
  for (std::size_t s = 0; s < num_sites; ++s)
    for (int a = 0; a < 6; ++a)
      if (lat.neighbour(s, a, +1) >= 0) {
        kept[6 * s + a] = rng.bernoulli(params.p);
        ++lattice_bonds;
      }
  net.construction = {construction_name(params.construction), lattice_bonds, 0, 0};
  if (params.construction == FiberConstruction::CutEveryFiber) cut_every_fiber(lat, rng, kept);
  if (params.construction == FiberConstruction::LoopCut) {
    std::function<bool(std::size_t)> in_hole;
    if (params.hole) in_hole = [&](std::size_t s) { return params.hole(site_position(s)); };
    net.construction.loops_cut = cut_closed_loops(lat, params.p, params.seed, in_hole, kept);
  }
  for (std::size_t s = 0; s < num_sites; ++s)
    for (int a = 0; a < 6; ++a)
      if (kept[6 * s + a]) net.bonds.push_back({node_of[6 * s + a], node_of[6 * lat.neighbour(s, a, +1) + a]});
  net.construction.built_bonds = net.num_bonds();
  for (std::size_t s = 0; s < num_sites; ++s)
    for (int a = 0; a < 6; ++a) {
      const int prev = lat.neighbour(s, a, -1);
      if (prev < 0 || !kept[6 * s + a] || !kept[6 * prev + a]) continue;
      const int next = lat.neighbour(s, a, +1);
      net.triplets.push_back({node_of[6 * prev + a], node_of[6 * s + a], node_of[6 * next + a]});
    }
  return net;
}

} // namespace sf
