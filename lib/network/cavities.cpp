#include "network/cavities.hpp"

#include <sstream>

#include "core/error.hpp"
#include "core/rng.hpp"

namespace sf {

double distance_to_centre(const Box &box, Vec3 r, const Cavity &c) { return norm(box.delta(c.centre, r)); }

namespace {

// k^3 cavities on a cubic grid of spacing 2R (1 + 1e-3) centred at the origin.
std::vector<Cavity> packed_cavities(const Box &box, int count, double radius)
{
  int k = 1;
  while (k * k * k < count) ++k;
  const double spacing = 2.0 * radius * (1.0 + 1e-3), half = 0.5 * (k - 1) * spacing;
  std::ostringstream why;
  if (k * k * k != count) why << "packed cavities need a cube number (1, 8, 27, ...), not " << count;
  else if (half > 0.5 * box.H - 2.0 * radius)
    why << count << " packed cavities of radius " << radius << " reach z = +-" << half
        << ", closer than 2R to the fixed layers at z = +-" << 0.5 * box.H;
  else if (box.L - 2.0 * half <= 2.0 * radius)
    why << count << " packed cavities of radius " << radius << " overlap their periodic images in a box of side " << box.L;
  if (!why.str().empty()) throw InputError(why.str());
  std::vector<Cavity> cavities;
  for (int i = 0; i < k; ++i)
    for (int j = 0; j < k; ++j)
      for (int l = 0; l < k; ++l) cavities.push_back({{i * spacing - half, j * spacing - half, l * spacing - half}, radius});
  return cavities;
}

} // namespace

std::vector<Cavity> place_cavities(const Box &box, int count, double radius, std::uint64_t seed, bool packed)
{
  std::ostringstream why;
  if (count < 0) why << "cavity count " << count << " is negative";
  else if (count > 0 && !(radius > 0)) why << "cavity radius " << radius << " must be positive";
  else if (count > 0 && 2.0 * radius > 0.5 * box.H)
    why << "cavity radius " << radius << " does not fit the box: a centre must lie at least 2R = " << 2 * radius
        << " from the fixed layers at z = +-" << 0.5 * box.H << ", so R <= " << 0.25 * box.H;
  if (!why.str().empty()) throw InputError(why.str());

  std::vector<Cavity> cavities;
  if (count == 0) return cavities;
  if (packed) return packed_cavities(box, count, radius);
  if (count == 1) return {Cavity{{0, 0, 0}, radius}};

  Rng rng = make_rng(seed, Stream::Cavities);
  const double zmax = 0.5 * box.H - 2.0 * radius;
  constexpr int kAttempts = 100000;
  for (int attempt = 0; attempt < kAttempts && static_cast<int>(cavities.size()) < count; ++attempt) {
    const Vec3 c{rng.uniform(-0.5 * box.L, 0.5 * box.L), rng.uniform(-0.5 * box.L, 0.5 * box.L), rng.uniform(-zmax, zmax)};
    bool clear = true;
    for (const auto &other : cavities) clear = clear && distance_to_centre(box, c, other) > 2.0 * radius;
    if (clear) cavities.push_back({c, radius});
  }
  if (static_cast<int>(cavities.size()) < count) {
    std::ostringstream msg;
    msg << "could not place " << count << " cavities of radius " << radius << " (placed " << cavities.size() << " in "
        << kAttempts << " attempts): reduce the count or the radius";
    throw InputError(msg.str());
  }
  return cavities;
}

bool inside_a_cavity(const Box &box, Vec3 r, const std::vector<Cavity> &cavities)
{
  for (const auto &c : cavities)
    if (distance_to_centre(box, r, c) < c.radius) return true;
  return false;
}

Carving carve_cavities(FiberNetwork &net, const std::vector<Cavity> &cavities)
{
  Carving carving;
  if (cavities.empty()) return carving;
  std::vector<std::uint8_t> remove(net.num_nodes(), 0);
  for (int i = 0; i < net.num_nodes(); ++i) remove[i] = inside_a_cavity(net.box, net.position[i], cavities);
  // Several phantom nodes share a site; a cavity holds few sites, so a linear search is enough.
  for (int i = 0; i < net.num_nodes(); ++i) {
    if (!remove[i]) continue;
    bool seen = false;
    for (const Vec3 &s : carving.removed_sites) seen = seen || norm(net.position[i] - s) < 1e-9;
    if (!seen) carving.removed_sites.push_back(net.position[i]);
  }
  std::vector<CutBond> cut; // survivor still in old numbering
  for (const auto &b : net.bonds)
    if (remove[b[0]] != remove[b[1]]) {
      const int survivor = remove[b[0]] ? b[1] : b[0];
      cut.push_back({survivor, net.position[survivor == b[0] ? b[1] : b[0]]});
    }
  const std::vector<int> new_index = net.remove_nodes(remove);
  for (auto &c : cut) c.survivor = new_index[c.survivor];
  carving.cut_bonds = std::move(cut);
  return carving;
}

} // namespace sf
