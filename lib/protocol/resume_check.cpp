#include "protocol/resume_check.hpp"

#include <cctype>
#include <set>
#include <sstream>
#include <vector>

#include "core/error.hpp"
#include "observe/h5.hpp"

namespace sf {

namespace {
bool is_option_name(const std::string &token)
{
  return token.size() > 1 && token[0] == '-' && (std::isalpha(static_cast<unsigned char>(token[1])) || token[1] == '_');
}

// -pretreated_from says where the pretreated state was taken from, which does not change it (the
// same pretreatment, tests/cli/composite_resume.sh): a run may resume with or without it.
const std::set<std::string> kNotCompared = {"output", "resume", "progress", "realizations", "first_realization", "skip_realizations", "abort_after_step",
                                            "snapshot_strains", "scene_name", "network_write_lammps", "shear_gamma_max", "help",
                                            "pretreated_from"};
} // namespace

std::map<std::string, std::string> parse_option_text(const std::string &text)
{
  std::map<std::string, std::string> options;
  std::istringstream in(text);
  std::string token, name;
  while (in >> token) {
    if (is_option_name(token)) {
      name = token.substr(1);
      options[name] = "";
    } else if (!name.empty()) {
      options[name] += (options[name].empty() ? "" : " ") + token;
    }
  }
  return options;
}

void check_same_options(const std::string &stored, const std::string &current, const std::string &path)
{
  const auto before = parse_option_text(stored), now = parse_option_text(current);
  std::set<std::string> names;
  for (const auto &[name, value] : before) names.insert(name);
  for (const auto &[name, value] : now) names.insert(name);
  for (const std::string &name : names) {
    if (kNotCompared.count(name)) continue;
    const auto a = before.find(name), b = now.find(name);
    const std::string was = a == before.end() ? "(not set: the default)" : a->second.empty() ? "(set)" : a->second;
    const std::string is = b == now.end() ? "(not set: the default)" : b->second.empty() ? "(set)" : b->second;
    if (was != is)
      throw InputError("-" + name + " is " + is + " in this run but " + was + " in " + path +
                       ", which would mix two models in one file: use the file's options, another -output, or -resume false to start afresh");
  }
}

void check_same_network(const std::string &path, const FiberNetwork &net)
{
  const h5::File f = h5::File::open_read(path);
  const std::vector<std::int64_t> bonds = f.read_ints("/network/bonds");
  const std::vector<double> positions = f.read_doubles("/network/positions");
  bool same = bonds.size() == 2 * net.bonds.size() && positions == net.flat_positions();
  for (std::size_t b = 0; same && b < net.bonds.size(); ++b)
    same = bonds[2 * b] == net.bonds[b][0] && bonds[2 * b + 1] == net.bonds[b][1];
  if (!same)
    throw InputError("the network stored in " + path +
                     " is not the one these options build (another construction, seed or version): use another -output, or -resume false to start afresh");
}

} // namespace sf
