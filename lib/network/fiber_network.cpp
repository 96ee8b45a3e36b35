#include "network/fiber_network.hpp"

#include <algorithm>

namespace sf {

std::vector<double> FiberNetwork::flat_positions() const
{
  std::vector<double> x;
  x.reserve(3 * position.size());
  for (const auto &p : position) x.insert(x.end(), {p.x, p.y, p.z});
  return x;
}

std::vector<int> FiberNetwork::degrees() const
{
  std::vector<int> deg(position.size(), 0);
  for (const auto &b : bonds) {
    ++deg[b[0]];
    ++deg[b[1]];
  }
  return deg;
}

void FiberNetwork::renumber(const std::vector<int> &new_index)
{
  const std::size_t n = position.size();
  std::vector<Vec3> pos(n);
  std::vector<std::uint8_t> fix(n), cav(n);
  for (std::size_t i = 0; i < n; ++i) {
    pos[new_index[i]] = position[i];
    fix[new_index[i]] = fixed[i];
    cav[new_index[i]] = cavity_boundary[i];
  }
  position.swap(pos);
  fixed.swap(fix);
  cavity_boundary.swap(cav);
  for (auto &b : bonds) {
    b = {new_index[b[0]], new_index[b[1]]};
    if (b[0] > b[1]) std::swap(b[0], b[1]);
  }
  for (auto &t : triplets) {
    t = {new_index[t[0]], new_index[t[1]], new_index[t[2]]};
    if (t[0] > t[2]) std::swap(t[0], t[2]);
  }
  std::sort(bonds.begin(), bonds.end());
  std::sort(triplets.begin(), triplets.end(), [](const auto &a, const auto &b) {
    return std::array{a[1], a[0], a[2]} < std::array{b[1], b[0], b[2]};
  });
}

std::vector<int> FiberNetwork::remove_nodes(const std::vector<std::uint8_t> &remove)
{
  const int n = num_nodes();
  std::vector<int> new_index(n, -1);
  int kept = 0;
  for (int i = 0; i < n; ++i)
    if (!remove[i]) new_index[i] = kept++;

  std::vector<std::uint8_t> lost(n, 0);
  std::vector<std::array<int, 2>> kept_bonds;
  for (const auto &b : bonds) {
    if (remove[b[0]] || remove[b[1]]) {
      lost[b[0]] = lost[b[1]] = 1;
      continue;
    }
    kept_bonds.push_back({new_index[b[0]], new_index[b[1]]});
  }
  std::vector<std::array<int, 3>> kept_triplets;
  for (const auto &t : triplets)
    if (!remove[t[0]] && !remove[t[1]] && !remove[t[2]])
      kept_triplets.push_back({new_index[t[0]], new_index[t[1]], new_index[t[2]]});

  std::vector<Vec3> pos;
  std::vector<std::uint8_t> fix, cav;
  for (int i = 0; i < n; ++i) {
    if (remove[i]) continue;
    pos.push_back(position[i]);
    fix.push_back(fixed[i]);
    cav.push_back(cavity_boundary[i] || lost[i]);
  }
  position.swap(pos);
  fixed.swap(fix);
  cavity_boundary.swap(cav);
  bonds.swap(kept_bonds);
  triplets.swap(kept_triplets);
  return new_index;
}

} // namespace sf
