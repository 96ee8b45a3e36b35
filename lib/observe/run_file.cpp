#include "observe/run_file.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "core/build_revision.hpp"
#include "core/cpu_time.hpp"
#include "network/spanning_fibers.hpp"
#include "observe/h5.hpp"
#include "observe/modulus.hpp"

namespace sf {

namespace {
// The per-step table, column by column; one list serves writing and reading.
struct RealColumn {
  const char *name;
  double StepRow::*member;
};
struct FiberColumn {
  const char *name;
  double FiberObservables::*member;
};
struct IntColumn {
  const char *name;
  std::int64_t StepRow::*member;
};
constexpr RealColumn kRealColumns[] = {{"gamma", &StepRow::gamma},   {"E_total", &StepRow::e_total},
                                       {"gnorm", &StepRow::gnorm},   {"wall_seconds", &StepRow::seconds},
                                       {"curvature_bound", &StepRow::curvature_bound}};
constexpr FiberColumn kFiberColumns[] = {{"E_FB", &FiberObservables::e_fb},         {"E_stretch", &FiberObservables::e_stretch},
                                         {"E_bend", &FiberObservables::e_bend},     {"sigma", &FiberObservables::sigma},
                                         {"T_FB", &FiberObservables::tension},      {"U_NA", &FiberObservables::nonaffinity}};
struct AttachedColumn {
  const char *name;
  double AttachmentObservables::*member;
};
constexpr AttachedColumn kAttachedColumns[] = {{"E_inclusion", &AttachmentObservables::e_inclusion},
                                               {"E_linker", &AttachmentObservables::e_linker},
                                               {"linker_length_mean", &AttachmentObservables::linker_length_mean},
                                               {"linker_rest_mean", &AttachmentObservables::linker_rest_mean}};
constexpr IntColumn kIntColumns[] = {{"iterations", &StepRow::iterations},
                                     {"polish_iterations", &StepRow::polish_iterations},
                                     {"evaluations", &StepRow::evaluations},
                                     {"reason", &StepRow::reason}};

template <std::size_t N> std::vector<std::int64_t> flatten(const std::vector<std::array<int, N>> &v)
{
  std::vector<std::int64_t> out;
  out.reserve(N * v.size());
  for (const auto &a : v) out.insert(out.end(), a.begin(), a.end());
  return out;
}
// The inclusion and linkers of the toy control: topology, z_I, endpoints, rest lengths.
void write_attachments(h5::File &f, const RunRecord &run, const FiberScene &scene)
{
  const SpringInclusion &inc = scene.inclusion;
  f.group("/inclusion");
  f.attribute("/inclusion", "N_n", static_cast<std::int64_t>(inc.num_nodes()));
  f.attribute("/inclusion", "N_b", static_cast<std::int64_t>(inc.bonds.size()));
  f.attribute("/inclusion", "z_I", inc.coordination());
  f.attribute("/inclusion", "first_node", static_cast<std::int64_t>(scene.first_inclusion_node()));
  std::vector<double> sites;
  for (const Vec3 &r : inc.sites) sites.insert(sites.end(), {r.x, r.y, r.z});
  f.write("/inclusion/sites", sites, {inc.sites.size(), 3});
  f.write("/inclusion/bonds", flatten(inc.bonds), {inc.bonds.size(), 2});
  if (!scene.linkers) return;
  f.group("/linkers");
  f.write("/linkers/pairs", flatten(scene.linkers->pairs()), {scene.linkers->size(), 2});
  f.write("/linkers/rest_lengths", run.linker_rest);
}

int free_fiber_nodes(const FiberScene &scene)
{
  int n = 0;
  for (int node : scene.energy->layout().node_of_dof) n += node < scene.network.num_nodes();
  return n;
}
} // namespace

std::string snapshot_group(std::int64_t step)
{
  char name[32];
  std::snprintf(name, sizeof name, "/snapshots/step_%04lld", static_cast<long long>(step));
  return name;
}

void write_run_file(const std::string &path, const RunRecord &run, const FiberScene &scene, const std::function<void(h5::File &)> &extra)
{
  h5::write_atomically(path, [&](h5::File &f) {
    f.attribute("/", "program", std::string("spherofiber"));
    f.attribute("/", "scene_name", run.scene_name);
    f.attribute("/", "options", run.options);
    f.attribute("/", "solver", run.solver);
    f.attribute("/", "builds", run.builds);
    f.attribute("/", "cpu_seconds", run.cpu_seconds + process_cpu_seconds() - run.cpu_clock_at_start);
    f.attribute("/", "seed", static_cast<std::int64_t>(run.seed));
    f.attribute("/", "realization", run.realization);
    f.attribute("/", "complete", static_cast<std::int64_t>(run.complete));

    const FiberNetwork &net = scene.network;
    const auto n = static_cast<hsize_t>(net.num_nodes());
    f.group("/network");
    f.attribute("/network", "N_n", static_cast<std::int64_t>(net.num_nodes()));
    f.attribute("/network", "N_b", static_cast<std::int64_t>(net.num_bonds()));
    f.attribute("/network", "N_triplets", static_cast<std::int64_t>(net.triplets.size()));
    f.attribute("/network", "N_free", static_cast<std::int64_t>(free_fiber_nodes(scene)));
    f.attribute("/network", "z", net.coordination());
    f.attribute("/network", "L", net.box.L);
    f.attribute("/network", "H", net.box.H);
    f.attribute("/network", "V_norm", net.box.norm_volume());
    f.attribute("/network", "construction", net.construction.name);
    if (net.construction.lattice_bonds > 0) {
      f.attribute("/network", "lattice_bonds", static_cast<std::int64_t>(net.construction.lattice_bonds));
      f.attribute("/network", "built_bonds", static_cast<std::int64_t>(net.construction.built_bonds));
      f.attribute("/network", "retained_fraction", net.construction.retained_fraction());
      f.attribute("/network", "loops_cut", static_cast<std::int64_t>(net.construction.loops_cut));
    }
    const PlateToPlateLines ropes = count_plate_to_plate_lines(net);
    f.attribute("/network", "N_plus", static_cast<std::int64_t>(ropes.stretched));
    f.attribute("/network", "N_minus", static_cast<std::int64_t>(ropes.shortened));
    f.write("/network/positions", net.flat_positions(), {n, 3});
    f.write("/network/bonds", flatten(net.bonds), {static_cast<hsize_t>(net.bonds.size()), 2});
    f.write("/network/triplets", flatten(net.triplets), {static_cast<hsize_t>(net.triplets.size()), 3});
    f.write("/network/fixed", std::vector<std::int64_t>(net.fixed.begin(), net.fixed.end()));
    std::vector<double> cav;
    for (const auto &c : scene.cavities) cav.insert(cav.end(), {c.centre.x, c.centre.y, c.centre.z, c.radius});
    f.write("/network/cavities", cav, {static_cast<hsize_t>(scene.cavities.size()), 4});
    const bool attached = scene.inclusion.num_nodes() > 0;
    if (attached) write_attachments(f, run, scene);

    f.group("/steps");
    std::vector<double> column(run.steps.size());
    for (const auto &c : kRealColumns) {
      for (std::size_t i = 0; i < run.steps.size(); ++i) column[i] = run.steps[i].*c.member;
      f.write(std::string("/steps/") + c.name, column);
    }
    for (const auto &c : kFiberColumns) {
      for (std::size_t i = 0; i < run.steps.size(); ++i) column[i] = run.steps[i].fiber.*c.member;
      f.write(std::string("/steps/") + c.name, column);
    }
    std::vector<std::int64_t> icolumn(run.steps.size());
    for (const auto &c : kIntColumns) {
      for (std::size_t i = 0; i < run.steps.size(); ++i) icolumn[i] = run.steps[i].*c.member;
      f.write(std::string("/steps/") + c.name, icolumn);
    }
    if (attached) {
      for (const auto &c : kAttachedColumns) {
        for (std::size_t i = 0; i < run.steps.size(); ++i) column[i] = run.steps[i].attached.*c.member;
        f.write(std::string("/steps/") + c.name, column);
      }
      for (std::size_t i = 0; i < run.steps.size(); ++i) icolumn[i] = run.steps[i].contraction_updates;
      f.write("/steps/contraction_updates", icolumn);
    }
    std::vector<double> gamma, efb;
    for (const auto &s : run.steps) {
      gamma.push_back(s.gamma);
      efb.push_back(s.fiber.e_fb);
    }
    f.write("/steps/G", apparent_modulus(gamma, efb, net.box.norm_volume()));

    f.group("/configuration");
    f.write("/configuration/reference", run.reference, {run.reference.size() / 3, 3});
    f.write("/configuration/latest", run.configuration, {run.configuration.size() / 3, 3});
    if (!run.snapshots.empty()) {
      f.group("/snapshots");
      std::vector<std::int64_t> steps;
      for (const Snapshot &s : run.snapshots) {
        const std::string g = snapshot_group(s.step);
        f.group(g);
        f.attribute(g, "gamma", s.gamma);
        f.write(g + "/positions", s.positions, {s.positions.size() / 3, 3});
        steps.push_back(s.step);
      }
      f.write("/snapshots/steps", steps);
    }
    if (extra) extra(f);
  });
}

RunRecord read_run_file(const std::string &path)
{
  h5::File f = h5::File::open_read(path);
  RunRecord run;
  run.scene_name = f.read_attribute_string("/", "scene_name");
  run.options = f.read_attribute_string("/", "options");
  run.solver = f.read_attribute_string("/", "solver");
  run.builds = f.has_attribute("/", "builds") ? f.read_attribute_string("/", "builds") : "unrecorded";
  run.cpu_seconds = f.has_attribute("/", "cpu_seconds") ? f.read_attribute_double("/", "cpu_seconds") : std::nan("");
  run.seed = static_cast<std::uint64_t>(f.read_attribute_int("/", "seed"));
  run.realization = f.read_attribute_int("/", "realization");
  run.complete = f.read_attribute_int("/", "complete") != 0;
  const std::size_t n = f.read_doubles("/steps/gamma").size();
  run.steps.resize(n);
  for (const auto &c : kRealColumns) {
    const auto v = f.read_doubles(std::string("/steps/") + c.name);
    for (std::size_t i = 0; i < n; ++i) run.steps[i].*c.member = v.at(i);
  }
  for (const auto &c : kFiberColumns) {
    const auto v = f.read_doubles(std::string("/steps/") + c.name);
    for (std::size_t i = 0; i < n; ++i) run.steps[i].fiber.*c.member = v.at(i);
  }
  for (const auto &c : kIntColumns) {
    const auto v = f.read_ints(std::string("/steps/") + c.name);
    for (std::size_t i = 0; i < n; ++i) run.steps[i].*c.member = v.at(i);
  }
  if (f.exists("/steps/E_linker")) {
    for (const auto &c : kAttachedColumns) {
      const auto v = f.read_doubles(std::string("/steps/") + c.name);
      for (std::size_t i = 0; i < n; ++i) run.steps[i].attached.*c.member = v.at(i);
    }
    const auto v = f.read_ints("/steps/contraction_updates");
    for (std::size_t i = 0; i < n; ++i) run.steps[i].contraction_updates = v.at(i);
  }
  if (f.exists("/linkers/rest_lengths")) run.linker_rest = f.read_doubles("/linkers/rest_lengths");
  run.reference = f.read_doubles("/configuration/reference");
  run.configuration = f.read_doubles("/configuration/latest");
  if (f.exists("/snapshots/steps"))
    for (std::int64_t step : f.read_ints("/snapshots/steps")) {
      const std::string g = snapshot_group(step);
      run.snapshots.push_back({step, f.read_attribute_double(g, "gamma"), f.read_doubles(g + "/positions")});
    }
  return run;
}

void take_up(RunRecord &run, double cpu_clock_at_start)
{
  run.cpu_clock_at_start = cpu_clock_at_start;
  const std::string build = build_revision();
  const std::size_t last = run.builds.rfind(',');
  const std::string latest = last == std::string::npos ? run.builds : run.builds.substr(last + 1);
  if (latest != build) run.builds += (run.builds.empty() ? "" : ",") + build;
}

} // namespace sf
