#include "inclusion/spring_inclusion.hpp"

#include <cmath>
#include <sstream>

#include "core/error.hpp"
#include "core/rng.hpp"

namespace sf {

InclusionType parse_inclusion_type(const std::string &name)
{
  if (name == "none") return InclusionType::None;
  if (name == "floppy") return InclusionType::Floppy;
  if (name == "rigid") return InclusionType::Rigid;
  throw InputError("unknown inclusion type '" + name + "' (none, floppy or rigid)");
}

const char *inclusion_type_name(InclusionType type)
{
  switch (type) {
  case InclusionType::Floppy: return "floppy";
  case InclusionType::Rigid: return "rigid";
  default: return "none";
  }
}

namespace {
std::vector<std::array<int, 2>> nearest_neighbour_bonds(const Box &box, const std::vector<Vec3> &sites, double length)
{
  std::vector<std::array<int, 2>> bonds;
  for (int i = 0; i < static_cast<int>(sites.size()); ++i)
    for (int j = i + 1; j < static_cast<int>(sites.size()); ++j)
      if (std::fabs(norm(box.delta(sites[i], sites[j])) - length) < 1e-9) bonds.push_back({i, j});
  return bonds;
}

void dilute_to_coordination(std::vector<std::array<int, 2>> &bonds, int num_nodes, const InclusionParams &params,
                            std::uint64_t seed)
{
  const auto target = static_cast<std::size_t>(std::lround(0.5 * params.floppy_z * num_nodes));
  std::vector<int> degree(num_nodes, 0);
  for (const auto &b : bonds) ++degree[b[0]], ++degree[b[1]];
  std::vector<int> order(bonds.size());
  for (std::size_t b = 0; b < order.size(); ++b) order[b] = static_cast<int>(b);
  Rng rng = make_rng(seed, Stream::Inclusion);
  rng.shuffle(order.data(), order.size());
  std::vector<std::uint8_t> removed(bonds.size(), 0);
  std::size_t remaining = bonds.size();
  for (int b : order) {
    if (remaining <= target) break;
    const auto [i, j] = bonds[b];
    if (degree[i] <= params.min_degree || degree[j] <= params.min_degree) continue;
    removed[b] = 1;
    --degree[i], --degree[j], --remaining;
  }
  if (remaining != target) {
    std::ostringstream msg;
    msg << "floppy inclusion: z_I = " << params.floppy_z << " needs " << target << " bonds, but only " << remaining
        << " can remain with every node keeping at least " << params.min_degree << " bonds";
    throw InputError(msg.str());
  }
  std::vector<std::array<int, 2>> kept;
  for (std::size_t b = 0; b < bonds.size(); ++b)
    if (!removed[b]) kept.push_back(bonds[b]);
  bonds.swap(kept);
}
} // namespace

SpringInclusion build_spring_inclusion(const Box &box, const std::vector<Vec3> &sites, const InclusionParams &params,
                                       std::uint64_t seed)
{
  SpringInclusion inc;
  if (params.type == InclusionType::None) return inc;
  if (sites.size() < 2) throw InputError("spring inclusion: the cavity holds fewer than two lattice sites");
  inc.sites = sites;
  inc.bond_length = params.bond_length;
  inc.bonds = nearest_neighbour_bonds(box, sites, params.bond_length);
  if (params.type == InclusionType::Floppy) {
    if (!(params.floppy_z > 0) || params.floppy_z > inc.coordination())
      throw InputError("floppy inclusion: target z_I = " + std::to_string(params.floppy_z) +
                       " must lie in (0, " + std::to_string(inc.coordination()) + "], the rigid inclusion's z_I");
    dilute_to_coordination(inc.bonds, inc.num_nodes(), params, seed);
  }
  return inc;
}

} // namespace sf
