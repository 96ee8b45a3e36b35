#include "interface/permanent_linkers.hpp"

#include <sstream>

#include "core/error.hpp"
#include "core/rng.hpp"

namespace sf {

namespace {
int site_index(const std::vector<Vec3> &sites, Vec3 r)
{
  for (std::size_t s = 0; s < sites.size(); ++s)
    if (norm(sites[s] - r) < 1e-9) return static_cast<int>(s);
  throw InputError("linker endpoint: a cut bond ends on a site outside the inclusion");
}
} // namespace

std::vector<std::array<int, 2>> choose_permanent_linkers(const std::vector<CutBond> &cut, const std::vector<Vec3> &sites,
                                                         int count, std::uint64_t seed)
{
  std::vector<int> order(cut.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  Rng rng = make_rng(seed, Stream::Linkers);
  rng.shuffle(order.data(), order.size());
  std::vector<std::array<int, 2>> chosen;
  std::vector<int> used_fiber_nodes;
  for (int c : order) {
    if (static_cast<int>(chosen.size()) == count) break;
    bool used = false;
    for (int n : used_fiber_nodes) used = used || n == cut[c].survivor;
    if (used) continue;
    used_fiber_nodes.push_back(cut[c].survivor);
    chosen.push_back({cut[c].survivor, site_index(sites, cut[c].removed_site)});
  }
  if (static_cast<int>(chosen.size()) < count) {
    std::ostringstream msg;
    msg << "linker count " << count << " exceeds the " << chosen.size()
        << " fiber nodes that lost a bond to the cavity: reduce -linker_count";
    throw InputError(msg.str());
  }
  return chosen;
}

} // namespace sf
