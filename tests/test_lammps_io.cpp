// LAMMPS data file export/import: round trip, hand-checked content, errors, shuffled IDs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <numeric>
#include <random>
#include <set>
#include <sstream>

#include "core/error.hpp"
#include "network/cavities.hpp"
#include "network/fcc_builder.hpp"
#include "network/lammps_io.hpp"

namespace {

using namespace sf;

// A fresh directory under GoogleTest's temp dir, removed with its contents at scope exit.
struct TempDir {
  std::string path = ::testing::TempDir() + "sf_lammps_XXXXXX";
  TempDir()
  {
    if (!mkdtemp(path.data())) ADD_FAILURE() << "mkdtemp failed for " << path;
  }
  ~TempDir()
  {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
};

std::vector<std::string> read_lines(const std::string &path)
{
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string s; std::getline(in, s);) lines.push_back(s);
  return lines;
}

void write_lines(const std::string &path, const std::vector<std::string> &lines)
{
  std::ofstream out(path);
  for (const auto &s : lines) out << s << '\n';
}

std::vector<std::string> tokens(const std::string &s)
{
  std::istringstream in(s.substr(0, s.find('#')));
  std::vector<std::string> t;
  for (std::string w; in >> w;) t.push_back(w);
  return t;
}

// Index of the line whose comment-free text is exactly `keyword`.
std::size_t find_keyword(const std::vector<std::string> &lines, const std::string &keyword)
{
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const auto t = tokens(lines[i]);
    std::string joined;
    for (const auto &w : t) joined += (joined.empty() ? "" : " ") + w;
    if (joined == keyword) return i;
  }
  ADD_FAILURE() << "keyword " << keyword << " not found";
  return 0;
}

// First data line of a section (skipping blank lines after the keyword).
std::vector<std::string> first_row(const std::vector<std::string> &lines, const std::string &keyword)
{
  for (std::size_t i = find_keyword(lines, keyword) + 1; i < lines.size(); ++i)
    if (const auto t = tokens(lines[i]); !t.empty()) return t;
  return {};
}

bool has_header(const std::vector<std::string> &lines, const std::vector<std::string> &want)
{
  for (const auto &s : lines)
    if (tokens(s) == want) return true;
  return false;
}

// Bonds as sorted pairs, triplets as (min(i,k), j, max(i,k)), after relabelling by `map`.
std::set<std::pair<int, int>> bond_set(const FiberNetwork &net, const std::vector<int> &map = {})
{
  std::set<std::pair<int, int>> s;
  for (auto b : net.bonds) {
    if (!map.empty()) b = {map[b[0]], map[b[1]]};
    s.insert({std::min(b[0], b[1]), std::max(b[0], b[1])});
  }
  return s;
}
std::set<std::array<int, 3>> triplet_set(const FiberNetwork &net, const std::vector<int> &map = {})
{
  std::set<std::array<int, 3>> s;
  for (auto t : net.triplets) {
    if (!map.empty()) t = {map[t[0]], map[t[1]], map[t[2]]};
    s.insert({std::min(t[0], t[2]), t[1], std::max(t[0], t[2])});
  }
  return s;
}

FiberNetwork tiny_network()
{
  FiberNetwork net;
  net.box.L = 8;
  net.box.H = 6;
  net.position = {{-2, 0, 3}, {0, 0, 1}, {2, 0.5, -1}};
  net.fixed = {1, 0, 0};
  net.cavity_boundary = {0, 0, 1};
  net.bonds = {{0, 1}, {1, 2}};
  net.triplets = {{0, 1, 2}};
  return net;
}

// Every construction exports and reads back to the same network (the LAMMPS comparison and
// -network_read_lammps use the default loop cut as they used the literal network).
class LammpsRoundTrip : public ::testing::TestWithParam<FiberConstruction> {};

TEST_P(LammpsRoundTrip, FccWithCavity)
{
  FiberNetwork net = build_fcc_network({32, 0.91, 7, GetParam()});
  carve_cavities(net, place_cavities(net.box, 1, 4.77, 7));
  ASSERT_GT(std::count(net.cavity_boundary.begin(), net.cavity_boundary.end(), 1), 0);
  const TempDir dir;
  const std::string path = dir.path + "/net.data";
  const FiberModuli moduli{7.25, 0.0031};
  write_lammps_data(net, moduli, path);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));

  FiberModuli got{0, 0};
  const FiberNetwork back = read_lammps_data(path, &got);
  ASSERT_EQ(back.num_nodes(), net.num_nodes());
  for (int i = 0; i < net.num_nodes(); ++i) {
    EXPECT_EQ(back.position[i].x, net.position[i].x);
    EXPECT_EQ(back.position[i].y, net.position[i].y);
    EXPECT_EQ(back.position[i].z, net.position[i].z);
  }
  EXPECT_EQ(back.fixed, net.fixed);
  EXPECT_EQ(back.cavity_boundary, net.cavity_boundary);
  EXPECT_EQ(bond_set(back), bond_set(net));
  EXPECT_EQ(triplet_set(back), triplet_set(net));
  EXPECT_EQ(back.rest_length, net.rest_length);
  EXPECT_EQ(back.box.L, net.box.L);
  EXPECT_EQ(back.box.H, net.box.H);
  EXPECT_EQ(got.ks, moduli.ks);
  EXPECT_EQ(got.kb, moduli.kb);
}

INSTANTIATE_TEST_SUITE_P(LammpsIo, LammpsRoundTrip,
                         ::testing::Values(FiberConstruction::Literal, FiberConstruction::CutEveryFiber, FiberConstruction::LoopCut));

TEST(LammpsIo, DeformedPositionsOverrideReference)
{
  const FiberNetwork net = tiny_network();
  std::vector<Vec3> moved = net.position;
  for (auto &r : moved) r.x += 0.1 * r.z; // a small shear
  const TempDir dir;
  const std::string path = dir.path + "/sheared.data";
  write_lammps_data(net, {}, path, &moved);
  const FiberNetwork back = read_lammps_data(path);
  for (int i = 0; i < net.num_nodes(); ++i) EXPECT_EQ(back.position[i].x, moved[i].x);
}

TEST(LammpsIo, TinyNetworkContent)
{
  const TempDir dir;
  const std::string path = dir.path + "/tiny.data";
  write_lammps_data(tiny_network(), FiberModuli{10.0, 0.001}, path);
  const auto lines = read_lines(path);
  ASSERT_FALSE(lines.empty());
  EXPECT_NE(lines[0].find("spherofiber"), std::string::npos);
  EXPECT_NE(lines[0].find("LAMMPS convention"), std::string::npos);
  bool boundary = false;
  for (const auto &s : lines) boundary = boundary || s.find("boundary p p f") != std::string::npos;
  EXPECT_TRUE(boundary);
  EXPECT_TRUE(has_header(lines, {"3", "atoms"}));
  EXPECT_TRUE(has_header(lines, {"2", "bonds"}));
  EXPECT_TRUE(has_header(lines, {"1", "angles"}));
  EXPECT_TRUE(has_header(lines, {"-4", "4", "xlo", "xhi"}));
  EXPECT_TRUE(has_header(lines, {"-4", "4", "zlo", "zhi"}));
  EXPECT_NE(std::find(lines.begin(), lines.end(), "# H = 6"), lines.end());
  EXPECT_EQ(first_row(lines, "Bond Coeffs"), (std::vector<std::string>{"1", "5", "2.8284271247461903"}));
  EXPECT_EQ(first_row(lines, "Angle Coeffs"), (std::vector<std::string>{"1", "0.0005", "180"}));
  EXPECT_EQ(first_row(lines, "Atoms"), (std::vector<std::string>{"1", "1", "2", "-2", "0", "3"})); // fixed
  EXPECT_EQ(first_row(lines, "Angles"), (std::vector<std::string>{"1", "1", "1", "2", "3"}));
  const auto atoms = find_keyword(lines, "Atoms");
  EXPECT_EQ(tokens(lines[atoms + 4]), (std::vector<std::string>{"3", "1", "3", "2", "0.5", "-1"})); // cavity
}

TEST(LammpsIo, Errors)
{
  const TempDir tmp;
  const std::string &dir = tmp.path;
  auto message = [](const std::string &path) {
    try {
      read_lammps_data(path);
    } catch (const InputError &e) {
      return std::string(e.what());
    }
    ADD_FAILURE() << "no InputError for " << path;
    return std::string();
  };

  const std::string missing = dir + "/does_not_exist.data";
  EXPECT_NE(message(missing).find(missing), std::string::npos);

  const std::string unwritable = dir + "/no_such_dir/net.data";
  try {
    write_lammps_data(tiny_network(), {}, unwritable);
    ADD_FAILURE() << "write to a missing directory succeeded";
  } catch (const InputError &e) {
    EXPECT_NE(std::string(e.what()).find(unwritable), std::string::npos);
  }

  const std::string good = dir + "/good.data";
  write_lammps_data(build_fcc_network({8, 1.0, 3}), {}, good);
  const auto lines = read_lines(good);
  const std::size_t bonds = find_keyword(lines, "Bonds");

  // Truncated in the Bonds section (three entries kept).
  const std::string truncated = dir + "/truncated.data";
  write_lines(truncated, std::vector<std::string>(lines.begin(), lines.begin() + bonds + 5));
  const std::string trunc_msg = message(truncated);
  EXPECT_NE(trunc_msg.find(truncated), std::string::npos);
  EXPECT_NE(trunc_msg.find("Bonds"), std::string::npos) << trunc_msg;

  // First bond refers to atom 999 (line bonds + 3, 1-based).
  auto bad = lines;
  auto t = tokens(bad[bonds + 2]);
  ASSERT_EQ(t.size(), 4u);
  bad[bonds + 2] = t[0] + " " + t[1] + " " + t[2] + " 999";
  const std::string unknown = dir + "/unknown_atom.data";
  write_lines(unknown, bad);
  const std::string unknown_msg = message(unknown);
  EXPECT_NE(unknown_msg.find(unknown + ":" + std::to_string(bonds + 3)), std::string::npos) << unknown_msg;
  EXPECT_NE(unknown_msg.find("999"), std::string::npos) << unknown_msg;

  // Non-numeric coordinate.
  bad = lines;
  const std::size_t atoms = find_keyword(lines, "Atoms");
  t = tokens(bad[atoms + 2]);
  bad[atoms + 2] = t[0] + " " + t[1] + " " + t[2] + " abc " + t[4] + " " + t[5];
  const std::string nonnum = dir + "/nonnumeric.data";
  write_lines(nonnum, bad);
  EXPECT_NE(message(nonnum).find(nonnum + ":" + std::to_string(atoms + 3)), std::string::npos);

  // Missing Atoms section.
  bad = lines;
  bad[atoms] = "";
  const std::string noatoms = dir + "/no_atoms.data";
  write_lines(noatoms, bad);
  EXPECT_NE(message(noatoms).find(noatoms), std::string::npos);
}

TEST(LammpsIo, ShuffledSparseAtomIds)
{
  // Distinct positions (offset per node) so nodes can be matched by position afterwards.
  FiberNetwork net = build_fcc_network({8, 0.9, 5});
  carve_cavities(net, {Cavity{{0, 0, 0}, 2.0}});
  std::vector<Vec3> pos = net.position;
  for (int i = 0; i < net.num_nodes(); ++i) pos[i].x += 1e-3 * i;
  const TempDir tmp;
  const std::string &dir = tmp.path;
  write_lammps_data(net, {}, dir + "/ordered.data", &pos);

  // New IDs: a random permutation of 1..n with every ID above n/2 moved up by 1000 (a gap).
  const int n = net.num_nodes();
  std::mt19937 gen(11);
  std::vector<long long> new_id(n + 1);
  std::iota(new_id.begin(), new_id.end(), 0);
  std::shuffle(new_id.begin() + 1, new_id.end(), gen);
  for (auto &id : new_id)
    if (id > n / 2) id += 1000;
  auto relabel = [&](const std::string &tok) { return std::to_string(new_id[std::stoi(tok)]); };

  // Rewrite IDs and shuffle the lines inside Atoms, Bonds and Angles; add write_data's
  // image flags and a Velocities section.
  auto lines = read_lines(dir + "/ordered.data");
  std::vector<std::string> out, block;
  std::string section;
  auto flush = [&] {
    std::shuffle(block.begin(), block.end(), gen);
    out.insert(out.end(), block.begin(), block.end());
    block.clear();
  };
  std::vector<std::string> velocities;
  for (const auto &s : lines) {
    auto t = tokens(s);
    if (t.empty() || !(std::isdigit(static_cast<unsigned char>(t[0][0])) || t[0][0] == '-')) {
      flush();
      if (!t.empty()) section = t[0];
      out.push_back(s);
      continue;
    }
    std::string row;
    if (section == "Atoms") {
      row = relabel(t[0]) + " " + t[1] + " " + t[2] + " " + t[3] + " " + t[4] + " " + t[5] + " 0 0 0";
      velocities.push_back(relabel(t[0]) + " 0 0 0");
    } else if (section == "Bonds") {
      row = t[0] + " " + t[1] + " " + relabel(t[2]) + " " + relabel(t[3]);
    } else if (section == "Angles") {
      row = t[0] + " " + t[1] + " " + relabel(t[2]) + " " + relabel(t[3]) + " " + relabel(t[4]);
    } else {
      out.push_back(s);
      continue;
    }
    block.push_back(row);
  }
  flush();
  out.push_back("");
  out.push_back("Velocities");
  out.push_back("");
  out.insert(out.end(), velocities.begin(), velocities.end());
  write_lines(dir + "/shuffled.data", out);

  const FiberNetwork back = read_lammps_data(dir + "/shuffled.data");
  ASSERT_EQ(back.num_nodes(), n);
  ASSERT_EQ(back.num_bonds(), net.num_bonds());
  ASSERT_EQ(back.triplets.size(), net.triplets.size());
  // Map read nodes to original nodes by (unique) position.
  std::map<std::array<double, 3>, int> by_pos;
  for (int i = 0; i < n; ++i) by_pos[{pos[i].x, pos[i].y, pos[i].z}] = i;
  ASSERT_EQ(static_cast<int>(by_pos.size()), n);
  std::vector<int> map(n, -1);
  for (int i = 0; i < n; ++i) {
    const auto it = by_pos.find({back.position[i].x, back.position[i].y, back.position[i].z});
    ASSERT_NE(it, by_pos.end());
    map[i] = it->second;
    EXPECT_EQ(back.fixed[i], net.fixed[map[i]]);
    EXPECT_EQ(back.cavity_boundary[i], net.cavity_boundary[map[i]]);
  }
  EXPECT_EQ(bond_set(back, map), bond_set(net));
  EXPECT_EQ(triplet_set(back, map), triplet_set(net));
  // Nodes come out in ascending new-ID order.
  for (int i = 0; i + 1 < n; ++i) EXPECT_LT(new_id[map[i] + 1], new_id[map[i + 1] + 1]);
}

} // namespace
