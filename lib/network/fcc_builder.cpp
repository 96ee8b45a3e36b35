#include "network/fcc_builder.hpp"

#include <cmath>
#include <string>

#include "core/error.hpp"
#include "core/rng.hpp"

namespace sf {

namespace {

// Removes one bond, chosen uniformly among the bond slots of the line, from every lattice line:
// the lines along an axis with a z component run from the bottom layer to the top one; the
// lines in the xy plane close around the periodic box. neighbour(site, axis, dir) gives the
// next site along the line (-1 beyond a fixed layer).
template <class Neighbour> void cut_every_fiber(std::size_t num_sites, const Neighbour &neighbour, Rng &rng, std::vector<std::uint8_t> &kept)
{
  std::vector<std::uint8_t> visited(6 * num_sites, 0);
  std::vector<std::size_t> slots;
  for (int a = 0; a < 6; ++a)
    for (std::size_t start = 0; start < num_sites; ++start) {
      if (visited[6 * start + a] || (kFccAxes[a][2] != 0 && neighbour(start, a, -1) >= 0)) continue; // not a line's first site
      slots.clear();
      for (int s = static_cast<int>(start); s >= 0 && !visited[6 * s + a]; s = neighbour(s, a, +1)) {
        visited[6 * s + a] = 1;
        if (neighbour(s, a, +1) >= 0) slots.push_back(6 * s + a);
      }
      if (!slots.empty()) kept[slots[rng.below(slots.size())]] = 0;
    }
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

  // Site index (u, v, w) in [0, n)^3 with u + v + w even; -1 marks a non-site.
  std::vector<int> site_of(n * n * n, -1);
  std::vector<std::array<int, 3>> sites;
  for (int w = 0; w < n; ++w)
    for (int v = 0; v < n; ++v)
      for (int u = 0; u < n; ++u)
        if ((u + v + w) % 2 == 0) {
          site_of[(w * n + v) * n + u] = static_cast<int>(sites.size());
          sites.push_back({u, v, w});
        }

  Rng rng = make_rng(params.seed, Stream::Network);
  // node_of[6 * site + axis]: the phantom node at that site carrying that axis.
  std::vector<int> node_of(6 * sites.size());
  for (std::size_t s = 0; s < sites.size(); ++s) {
    int axes[6] = {0, 1, 2, 3, 4, 5};
    rng.shuffle(axes, 6);
    const Vec3 r{2.0 * sites[s][0] - (n - 1), 2.0 * sites[s][1] - (n - 1), 2.0 * sites[s][2] - (n - 1)};
    for (int pair = 0; pair < 3; ++pair) {
      const int node = net.num_nodes();
      net.position.push_back(r);
      net.fixed.push_back(std::fabs(std::fabs(r.z) - top) < 1e-9);
      net.cavity_boundary.push_back(0);
      node_of[6 * s + axes[2 * pair]] = node;
      node_of[6 * s + axes[2 * pair + 1]] = node;
    }
  }

  auto neighbour = [&](std::size_t s, int axis, int dir) {
    const int w = sites[s][2] + dir * kFccAxes[axis][2];
    if (w < 0 || w >= n) return -1; // z is bounded by the fixed layers
    const int u = (sites[s][0] + dir * kFccAxes[axis][0] + n) % n;
    const int v = (sites[s][1] + dir * kFccAxes[axis][1] + n) % n;
    return site_of[(w * n + v) * n + u];
  };

  // kept[6 * site + axis]: the bond from this site in +axis direction survived dilution.
  std::vector<std::uint8_t> kept(6 * sites.size(), 0);
  for (std::size_t s = 0; s < sites.size(); ++s)
    for (int a = 0; a < 6; ++a)
      if (neighbour(s, a, +1) >= 0) kept[6 * s + a] = rng.bernoulli(params.p);
  if (params.cut_fibers) cut_every_fiber(sites.size(), neighbour, rng, kept);
  for (std::size_t s = 0; s < sites.size(); ++s)
    for (int a = 0; a < 6; ++a)
      if (kept[6 * s + a]) net.bonds.push_back({node_of[6 * s + a], node_of[6 * neighbour(s, a, +1) + a]});
  for (std::size_t s = 0; s < sites.size(); ++s)
    for (int a = 0; a < 6; ++a) {
      const int prev = neighbour(s, a, -1);
      if (prev < 0 || !kept[6 * s + a] || !kept[6 * prev + a]) continue;
      const int next = neighbour(s, a, +1);
      net.triplets.push_back({node_of[6 * prev + a], node_of[6 * s + a], node_of[6 * next + a]});
    }
  return net;
}

} // namespace sf
