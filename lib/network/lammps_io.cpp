#include "network/lammps_io.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <unordered_map>

#include "core/error.hpp"

namespace sf {

namespace {

constexpr int kTypeFree = 1, kTypeFixed = 2, kTypeCavity = 3, kTypeFixedCavity = 4;

// Shortest "%.Ng" form (N = 15, 16, 17) that parses back to the same double.
std::string num(double v)
{
  char buf[64];
  for (int digits = 15; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

} // namespace

void write_lammps_data(const FiberNetwork &net, const FiberModuli &moduli, const std::string &path,
                       const std::vector<Vec3> *positions)
{
  const int n = net.num_nodes();
  const std::vector<Vec3> &pos = positions ? *positions : net.position;
  if (static_cast<int>(pos.size()) != n)
    throw InputError("cannot write " + path + ": " + std::to_string(pos.size()) + " positions for " +
                     std::to_string(n) + " nodes");
  auto flag = [](const std::vector<std::uint8_t> &f, int i) { return i < static_cast<int>(f.size()) && f[i]; };
  auto type_of = [&](int i) {
    const bool fix = flag(net.fixed, i), cav = flag(net.cavity_boundary, i);
    return cav ? (fix ? kTypeFixedCavity : kTypeCavity) : (fix ? kTypeFixed : kTypeFree);
  };
  int atom_types = 3;
  for (int i = 0; i < n; ++i) atom_types = std::max(atom_types, type_of(i));

  const std::string half = num(0.5 * net.box.L), mhalf = num(-0.5 * net.box.L);
  std::ostringstream out;
  // Line 1 is the title LAMMPS skips; "#" starts a comment everywhere else.
  out << "LAMMPS data file written by spherofiber; coefficients in LAMMPS convention "
         "(bond harmonic K = ks/2, angle cosine/squared K = kb/2); boundary p p f\n"
      << "# atom_style angle, units lj; z is non-periodic: use \"boundary p p f\"\n"
      << "# atom types: 1 free, 2 fixed layer, 3 free cavity boundary, 4 fixed cavity boundary\n"
      << "# H = " << num(net.box.H) << "\n\n"
      << n << " atoms\n" << atom_types << " atom types\n"
      << net.bonds.size() << " bonds\n1 bond types\n"
      << net.triplets.size() << " angles\n1 angle types\n\n"
      << mhalf << ' ' << half << " xlo xhi\n" << mhalf << ' ' << half << " ylo yhi\n"
      << mhalf << ' ' << half << " zlo zhi\n\nMasses\n\n";
  for (int t = 1; t <= atom_types; ++t) out << t << " 1\n";
  out << "\nBond Coeffs # harmonic\n\n1 " << num(0.5 * moduli.ks) << ' ' << num(net.rest_length) << '\n'
      << "\nAngle Coeffs # cosine/squared\n\n1 " << num(0.5 * moduli.kb) << " 180\n"
      << "\nAtoms # angle\n\n";
  for (int i = 0; i < n; ++i)
    out << i + 1 << " 1 " << type_of(i) << ' ' << num(pos[i].x) << ' ' << num(pos[i].y) << ' ' << num(pos[i].z)
        << '\n';
  if (!net.bonds.empty()) out << "\nBonds\n\n";
  for (std::size_t b = 0; b < net.bonds.size(); ++b)
    out << b + 1 << " 1 " << net.bonds[b][0] + 1 << ' ' << net.bonds[b][1] + 1 << '\n';
  if (!net.triplets.empty()) out << "\nAngles\n\n";
  for (std::size_t a = 0; a < net.triplets.size(); ++a) {
    const auto &t = net.triplets[a];
    out << a + 1 << " 1 " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << '\n';
  }

  // Write to a temporary file and rename it into place only once it is complete.
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (f) f << out.str();
    if (f) f.close();
    if (!f) {
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
      throw InputError("cannot write LAMMPS data file " + path);
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw InputError("cannot write LAMMPS data file " + path + " (rename failed)");
  }
}

namespace {

// One non-blank line split into whitespace-separated tokens ("#" comments removed).
struct Row {
  int line = 0;
  std::vector<std::string> tok;
};

struct Section {
  int line = 0; // line of the section keyword
  std::vector<Row> rows;
};

std::vector<std::string> tokenize(const std::string &s)
{
  std::istringstream in(s.substr(0, s.find('#')));
  std::vector<std::string> tok;
  for (std::string t; in >> t;) tok.push_back(t);
  return tok;
}

bool is_number(const std::string &t)
{
  double v;
  const auto res = std::from_chars(t.data(), t.data() + t.size(), v);
  return res.ec == std::errc() && res.ptr == t.data() + t.size();
}

class Reader {
public:
  explicit Reader(std::string path) : path_(std::move(path)) {}

  [[noreturn]] void fail(int line, const std::string &why) const
  {
    throw InputError(path_ + ":" + std::to_string(line) + ": " + why);
  }
  double real(const Row &r, std::size_t k) const
  {
    double v = 0;
    const std::string &t = r.tok[k];
    const auto res = std::from_chars(t.data(), t.data() + t.size(), v);
    if (res.ec != std::errc() || res.ptr != t.data() + t.size()) fail(r.line, "'" + t + "' is not a number");
    return v;
  }
  long long integer(const Row &r, std::size_t k) const
  {
    long long v = 0;
    const std::string &t = r.tok[k];
    const auto res = std::from_chars(t.data(), t.data() + t.size(), v);
    if (res.ec != std::errc() || res.ptr != t.data() + t.size()) fail(r.line, "'" + t + "' is not an integer");
    return v;
  }
  // Integer in [lo, hi].
  long long ranged(const Row &r, std::size_t k, long long lo, long long hi, const char *what) const
  {
    const long long v = integer(r, k);
    if (v < lo || v > hi) fail(r.line, std::string(what) + " " + std::to_string(v) + " is out of range");
    return v;
  }
  void fields(const Row &r, std::size_t want, const char *section) const
  {
    if (r.tok.size() != want)
      fail(r.line, std::string(section) + " entry has " + std::to_string(r.tok.size()) + " fields, expected " +
                       std::to_string(want));
  }
  // The named section, checked against its header count; nullptr if absent and count is 0.
  const Section *section(const std::map<std::string, Section> &sections, const std::string &name, long long count,
                         int eof_line) const
  {
    const auto it = sections.find(name);
    if (it == sections.end()) {
      if (count > 0) fail(eof_line, "missing section '" + name + "'");
      return nullptr;
    }
    if (static_cast<long long>(it->second.rows.size()) != count)
      fail(it->second.line, "section '" + name + "' has " + std::to_string(it->second.rows.size()) +
                                " entries but the header declares " + std::to_string(count));
    return &it->second;
  }

private:
  std::string path_;
};

} // namespace

FiberNetwork read_lammps_data(const std::string &path, FiberModuli *moduli_out)
{
  std::ifstream in(path);
  if (!in) throw InputError("cannot open LAMMPS data file " + path);
  std::vector<std::string> lines;
  for (std::string s; std::getline(in, s);) lines.push_back(s);
  const Reader rd(path);
  const int eof_line = static_cast<int>(lines.size()) + 1;

  // Header: line 1 is a title; then "count keyword" / "lo hi xlo xhi" lines up to the first
  // section keyword (a line not starting with a number).
  long long atoms = -1, bonds = 0, angles = 0, atom_types = -1, bond_types = 0, angle_types = 0;
  double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
  bool have_box[3] = {false, false, false};
  double H = -1;
  std::size_t i = 1;
  for (; i < lines.size(); ++i) {
    const Row r{static_cast<int>(i + 1), tokenize(lines[i])};
    if (r.tok.empty()) {
      // Our "# H = value" comment.
      std::istringstream c(lines[i]);
      std::string hash, key, eq, value;
      if (c >> hash >> key >> eq >> value && hash == "#" && key == "H" && eq == "=") {
        H = rd.real(Row{r.line, {value}}, 0);
        if (!(H > 0)) rd.fail(r.line, "H must be positive");
      }
      continue;
    }
    if (!is_number(r.tok[0])) break;
    std::size_t k = 0;
    while (k < r.tok.size() && is_number(r.tok[k])) ++k;
    std::string key;
    for (std::size_t m = k; m < r.tok.size(); ++m) key += (m > k ? " " : "") + r.tok[m];
    auto count = [&](long long &dst) {
      if (k != 1) rd.fail(r.line, "expected one count before '" + key + "'");
      dst = rd.ranged(r, 0, 0, INT32_MAX, key.c_str());
    };
    if (key == "atoms") count(atoms);
    else if (key == "bonds") count(bonds);
    else if (key == "angles") count(angles);
    else if (key == "atom types") count(atom_types);
    else if (key == "bond types") count(bond_types);
    else if (key == "angle types") count(angle_types);
    else if (key == "xlo xhi" || key == "ylo yhi" || key == "zlo zhi") {
      if (k != 2) rd.fail(r.line, "expected two bounds before '" + key + "'");
      const int d = key[0] - 'x';
      lo[d] = rd.real(r, 0);
      hi[d] = rd.real(r, 1);
      have_box[d] = true;
    } else if (key == "xy xz yz") {
      if (k != 3 || rd.real(r, 0) != 0 || rd.real(r, 1) != 0 || rd.real(r, 2) != 0)
        rd.fail(r.line, "triclinic boxes are not supported");
    } // other header keywords (dihedrals, impropers, extra ... per atom) are irrelevant here
  }
  const int header_end = i < lines.size() ? static_cast<int>(i + 1) : eof_line;
  if (atoms < 0) rd.fail(header_end, "header lacks the 'atoms' count");
  if (!have_box[0] || !have_box[1]) rd.fail(header_end, "header lacks 'xlo xhi' or 'ylo yhi'");
  if (atom_types < 0) atom_types = kTypeFixedCavity;

  // Sections: a keyword line followed by data lines (first token numeric).
  std::map<std::string, Section> sections;
  Section *current = nullptr;
  for (; i < lines.size(); ++i) {
    Row r{static_cast<int>(i + 1), tokenize(lines[i])};
    if (r.tok.empty()) continue;
    if (is_number(r.tok[0])) {
      if (!current) rd.fail(r.line, "data line outside a section");
      current->rows.push_back(std::move(r));
      continue;
    }
    std::string name;
    for (const auto &t : r.tok) name += (name.empty() ? "" : " ") + t;
    static const char *known[] = {"Masses", "Atoms", "Bonds", "Angles", "Bond Coeffs", "Angle Coeffs",
                                  "Velocities", "Pair Coeffs", "PairIJ Coeffs"};
    if (std::find(std::begin(known), std::end(known), name) == std::end(known))
      rd.fail(r.line, "unknown section '" + name + "'");
    if (sections.count(name)) rd.fail(r.line, "duplicate section '" + name + "'");
    current = &sections[name];
    current->line = r.line;
  }

  FiberNetwork net;
  const double L = hi[0] - lo[0];
  if (!(L > 0) || std::fabs((hi[1] - lo[1]) - L) > 1e-12 * L)
    rd.fail(header_end, "x and y box extents must be equal and positive");
  net.box.L = L;
  net.box.H = H > 0 ? H : L - 2.0;
  // Shift a box that is not centred at the origin (FiberNetwork's convention).
  const double shift[3] = {0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]), have_box[2] ? 0.5 * (lo[2] + hi[2]) : 0.0};

  if (sections.count("Masses")) // optional (masses may be set in the input script)
    for (const Row &r : rd.section(sections, "Masses", atom_types, eof_line)->rows) rd.fields(r, 2, "Masses");

  // Atoms: "id mol type x y z" with optional image flags; renumber densely in ID order.
  struct Atom {
    long long id;
    int type, line;
    Vec3 r;
  };
  std::vector<Atom> list;
  if (const Section *s = rd.section(sections, "Atoms", atoms, eof_line))
    for (const Row &r : s->rows) {
      if (r.tok.size() != 6 && r.tok.size() != 9) rd.fields(r, 6, "Atoms");
      Atom a{rd.ranged(r, 0, 1, INT64_MAX, "atom ID"), static_cast<int>(rd.ranged(r, 2, 1, atom_types, "atom type")),
             r.line, {rd.real(r, 3), rd.real(r, 4), rd.real(r, 5)}};
      if (a.type > kTypeFixedCavity) rd.fail(r.line, "atom type " + std::to_string(a.type) + " has no meaning here");
      for (int d = 0; d < 3; ++d)
        if (have_box[d] && !(a.r[d] >= lo[d] && a.r[d] <= hi[d]))
          rd.fail(r.line, "atom " + std::to_string(a.id) + " lies outside the box in " + std::string(1, static_cast<char>('x' + d)));
      for (int d = 0; d < 3; ++d)
        if (shift[d] != 0) a.r[d] -= shift[d];
      list.push_back(a);
    }
  std::stable_sort(list.begin(), list.end(), [](const Atom &a, const Atom &b) { return a.id < b.id; });
  std::unordered_map<long long, int> index;
  for (const Atom &a : list) {
    if (!index.emplace(a.id, net.num_nodes()).second) rd.fail(a.line, "duplicate atom ID " + std::to_string(a.id));
    net.position.push_back(a.r);
    net.fixed.push_back(a.type == kTypeFixed || a.type == kTypeFixedCavity);
    net.cavity_boundary.push_back(a.type == kTypeCavity || a.type == kTypeFixedCavity);
  }
  auto node = [&](const Row &r, std::size_t k) {
    const long long id = rd.integer(r, k);
    const auto it = index.find(id);
    if (it == index.end()) rd.fail(r.line, "reference to unknown atom " + std::to_string(id));
    return it->second;
  };

  // Bonds join two distinct atoms once, closer than half the box (so the minimum image is the
  // bond); angles are two of those bonds through their middle atom.
  std::set<std::pair<int, int>> bonded;
  if (const Section *s = rd.section(sections, "Bonds", bonds, eof_line))
    for (const Row &r : s->rows) {
      rd.fields(r, 4, "Bonds");
      rd.ranged(r, 1, 1, bond_types, "bond type");
      const int a = node(r, 2), b = node(r, 3);
      if (a == b) rd.fail(r.line, "bond from atom " + r.tok[2] + " to itself");
      if (!bonded.insert({std::min(a, b), std::max(a, b)}).second) rd.fail(r.line, "duplicate bond " + r.tok[2] + "-" + r.tok[3]);
      const double length = norm(net.box.delta(net.position[a], net.position[b]));
      if (!(length > 0 && length < 0.5 * net.box.L))
        rd.fail(r.line, "bond " + r.tok[2] + "-" + r.tok[3] + " has length " + std::to_string(length) + ", outside (0, L/2)");
      net.bonds.push_back({a, b});
    }
  if (const Section *s = rd.section(sections, "Angles", angles, eof_line))
    for (const Row &r : s->rows) {
      rd.fields(r, 5, "Angles");
      rd.ranged(r, 1, 1, angle_types, "angle type");
      const int a = node(r, 2), b = node(r, 3), c = node(r, 4);
      if (!bonded.count({std::min(a, b), std::max(a, b)}) || !bonded.count({std::min(b, c), std::max(b, c)}) || a == c)
        rd.fail(r.line, "angle " + r.tok[2] + "-" + r.tok[3] + "-" + r.tok[4] + " is not two distinct bonds through its middle atom");
      net.triplets.push_back({a, b, c});
    }

  // Coefficients: one (K, r0) and one (K, theta0 = 180) shared by all types.
  FiberModuli moduli;
  if (const Section *s = rd.section(sections, "Bond Coeffs", bond_types, eof_line))
    for (std::size_t b = 0; b < s->rows.size(); ++b) {
      const Row &r = s->rows[b];
      rd.fields(r, 3, "Bond Coeffs");
      rd.ranged(r, 0, 1, bond_types, "bond type");
      const double ks = 2.0 * rd.real(r, 1), r0 = rd.real(r, 2);
      if (b > 0 && (ks != moduli.ks || r0 != net.rest_length))
        rd.fail(r.line, "all bond types must share K and r0");
      if (!(ks >= 0) || !(r0 > 0)) rd.fail(r.line, "bond coefficients need K >= 0 and r0 > 0");
      moduli.ks = ks;
      net.rest_length = r0;
    }
  if (const Section *s = rd.section(sections, "Angle Coeffs", angle_types, eof_line))
    for (std::size_t a = 0; a < s->rows.size(); ++a) {
      const Row &r = s->rows[a];
      rd.fields(r, 3, "Angle Coeffs");
      rd.ranged(r, 0, 1, angle_types, "angle type");
      const double kb = 2.0 * rd.real(r, 1);
      if (!(kb >= 0)) rd.fail(r.line, "angle coefficient K must be >= 0");
      if (rd.real(r, 2) != 180.0) rd.fail(r.line, "theta0 must be 180 degrees (straight fibers)");
      if (a > 0 && kb != moduli.kb) rd.fail(r.line, "all angle types must share K");
      moduli.kb = kb;
    }
  if (moduli_out) *moduli_out = moduli;
  return net;
}

} // namespace sf
