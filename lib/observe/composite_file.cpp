#include "observe/composite_file.hpp"

#include "observe/h5.hpp"
#include "observe/run_file.hpp"

#include <utility>

namespace sf {

namespace {
// Columns as member pointers: one list serves writing and reading.
template <class Row, class T> struct Column {
  const char *name;
  T Row::*member;
};
constexpr Column<CompositeRow, double> kRowReals[] = {
  {"E_VM", &CompositeRow::e_vm},
  {"E_LS", &CompositeRow::e_linker},
  {"F_L", &CompositeRow::linker_force},
  {"linker_length_mean", &CompositeRow::linker_length_mean},
  {"linker_rest_mean", &CompositeRow::linker_rest_mean},
  {"A_L", &CompositeRow::activity},
  {"chi_L", &CompositeRow::chi}};
constexpr Column<CompositeRow, std::int64_t> kRowInts[] = {
  {"N_LS", &CompositeRow::linkers},
  {"N_LS_target", &CompositeRow::target},
  {"new_assignments", &CompositeRow::new_assignments},
  {"removed_vanished", &CompositeRow::vanished},
  {"removed_invalid", &CompositeRow::invalid},
  {"logged_intervals", &CompositeRow::intervals},
  {"N_new", &CompositeRow::cumulative_new},
  {"reconnections", &CompositeRow::reconnections},
  {"restarts", &CompositeRow::restarts},
  {"contraction_updates", &CompositeRow::contraction_updates}};
constexpr Column<PretreatSample, double> kSampleReals[] = {
  {"time", &PretreatSample::time}, {"E_VM", &PretreatSample::e_vm}, {"E_FB", &PretreatSample::e_fb}, {"E_LS", &PretreatSample::e_linker}};
constexpr Column<PretreatSample, std::int64_t> kSampleInts[] = {
  {"N_LS", &PretreatSample::linkers}, {"new_assignments", &PretreatSample::new_assignments}, {"i_to_h", &PretreatSample::i_to_h},
  {"h_to_i", &PretreatSample::h_to_i},  {"cells", &PretreatSample::cells},                     {"vertices", &PretreatSample::vertices}};
constexpr Column<ReconnectionCounts, long> kCounts[] = {{"i_to_h", &ReconnectionCounts::i_to_h},
                                                         {"h_to_i", &ReconnectionCounts::h_to_i},
                                                         {"rejected", &ReconnectionCounts::rejected},
                                                         {"reversals", &ReconnectionCounts::reversals},
                                                         {"dissolved", &ReconnectionCounts::dissolved}};

template <class Row, class T, std::size_t N>
void write_columns(h5::File &f, const std::string &group, const std::vector<Row> &rows, const Column<Row, T> (&columns)[N])
{
  for (const auto &c : columns) {
    std::vector<std::conditional_t<std::is_floating_point_v<T>, double, std::int64_t>> v;
    for (const Row &r : rows) v.push_back(r.*c.member);
    f.write(group + "/" + c.name, v);
  }
}

template <class Row, class T, std::size_t N>
void read_columns(const h5::File &f, const std::string &group, std::vector<Row> &rows, const Column<Row, T> (&columns)[N])
{
  for (const auto &c : columns) {
    if constexpr (std::is_floating_point_v<T>) {
      const auto v = f.read_doubles(group + "/" + c.name);
      rows.resize(v.size());
      for (std::size_t i = 0; i < v.size(); ++i) rows[i].*c.member = v[i];
    } else {
      const auto v = f.read_ints(group + "/" + c.name);
      rows.resize(v.size());
      for (std::size_t i = 0; i < v.size(); ++i) rows[i].*c.member = static_cast<T>(v[i]);
    }
  }
}

std::vector<std::int64_t> widen(const std::vector<int> &v) { return {v.begin(), v.end()}; }
std::vector<int> narrow(const std::vector<std::int64_t> &v) { return {v.begin(), v.end()}; }

// Topology of `m` under `prefix` (a group that exists).
void write_topology(h5::File &f, const std::string &prefix, const VertexMesh &m)
{
  f.attribute(prefix, "cells", static_cast<std::int64_t>(m.num_cells()));
  f.attribute(prefix, "vertices", static_cast<std::int64_t>(m.num_vertices));
  f.attribute(prefix, "next_polygon_id", m.next_polygon_id);
  f.write(prefix + "/polygon_offsets", widen(m.polygon_offsets));
  f.write(prefix + "/polygon_vertices", widen(m.polygon_vertices));
  f.write(prefix + "/polygon_ids", m.polygon_ids);
  f.write(prefix + "/cell_offsets", widen(m.cell_offsets));
  f.write(prefix + "/cell_polygons", widen(m.cell_polygons));
  f.write(prefix + "/cell_signs", std::vector<std::int64_t>(m.cell_signs.begin(), m.cell_signs.end()));
}

VertexMesh read_topology(const h5::File &f, const std::string &prefix)
{
  VertexMesh m;
  m.num_vertices = static_cast<int>(f.read_attribute_int(prefix, "vertices"));
  m.next_polygon_id = f.read_attribute_int(prefix, "next_polygon_id");
  m.polygon_offsets = narrow(f.read_ints(prefix + "/polygon_offsets"));
  m.polygon_vertices = narrow(f.read_ints(prefix + "/polygon_vertices"));
  m.polygon_ids = f.read_ints(prefix + "/polygon_ids");
  m.cell_offsets = narrow(f.read_ints(prefix + "/cell_offsets"));
  m.cell_polygons = narrow(f.read_ints(prefix + "/cell_polygons"));
  const auto signs = f.read_ints(prefix + "/cell_signs");
  m.cell_signs.assign(signs.begin(), signs.end());
  m.build_incidence();
  return m;
}
void write_counts(h5::File &f, const std::string &group, const ReconnectionCounts &counts)
{
  for (const auto &c : kCounts) f.attribute(group, std::string("reconnections_") + c.name, static_cast<std::int64_t>(counts.*c.member));
}

ReconnectionCounts read_counts(const h5::File &f, const std::string &group)
{
  ReconnectionCounts counts;
  for (const auto &c : kCounts) counts.*c.member = f.read_attribute_int(group, std::string("reconnections_") + c.name);
  return counts;
}

void write_linkers(h5::File &f, const std::string &prefix, const std::vector<SavedLinker> &linkers)
{
  std::vector<std::int64_t> nodes, ids;
  std::vector<double> rest;
  for (const SavedLinker &l : linkers) {
    nodes.push_back(l.fiber_node);
    ids.push_back(l.polygon_id);
    rest.push_back(l.rest_length);
  }
  f.write(prefix + "/fiber_node", nodes);
  f.write(prefix + "/polygon_id", ids);
  f.write(prefix + "/rest_length", rest);
}

std::vector<SavedLinker> read_linkers(const h5::File &f, const std::string &prefix)
{
  const auto nodes = f.read_ints(prefix + "/fiber_node"), ids = f.read_ints(prefix + "/polygon_id");
  const auto rest = f.read_doubles(prefix + "/rest_length");
  std::vector<SavedLinker> linkers;
  for (std::size_t i = 0; i < nodes.size(); ++i) linkers.push_back({nodes[i], ids.at(i), rest.at(i)});
  return linkers;
}
// The per-cell columns of CellsAtZero, written under /cells_at_zero (empty before gamma = 0).
constexpr std::pair<const char *, std::vector<double> CellsAtZero::*> kCellReals[] = {
  {"volume", &CellsAtZero::volume},     {"shape_index", &CellsAtZero::shape_index}, {"pressure", &CellsAtZero::pressure},
  {"tau_max", &CellsAtZero::tau_max},   {"anisotropy", &CellsAtZero::anisotropy}};

void write_cells(h5::File &f, const CellsAtZero &cells)
{
  if (cells.layer.empty()) return;
  f.group("/cells_at_zero");
  f.write("/cells_at_zero/layer", cells.layer);
  for (const auto &[name, member] : kCellReals) f.write(std::string("/cells_at_zero/") + name, cells.*member);
}

CellsAtZero read_cells(const h5::File &f)
{
  CellsAtZero cells;
  if (!f.exists("/cells_at_zero")) return cells;
  cells.layer = f.read_ints("/cells_at_zero/layer");
  for (const auto &[name, member] : kCellReals) cells.*member = f.read_doubles(std::string("/cells_at_zero/") + name);
  return cells;
}
} // namespace

void write_composite(h5::File &f, const CompositeRecord &r)
{
  write_columns(f, "/steps", r.rows, kRowReals);
  write_columns(f, "/steps", r.rows, kRowInts);
  f.group("/pretreatment");
  f.attribute("/pretreatment", "steps_done", r.pretreat_steps);
  f.attribute("/pretreatment", "step_seconds", r.pretreat_step_seconds);
  f.attribute("/pretreatment", "sweep_seconds", r.pretreat_sweep_seconds);
  f.attribute("/pretreatment", "setup_seconds", r.prerelax_seconds);
  write_columns(f, "/pretreatment", r.pretreatment, kSampleReals);
  write_columns(f, "/pretreatment", r.pretreatment, kSampleInts);

  f.group("/tissue");
  write_topology(f, "/tissue", r.mesh);
  f.attribute("/tissue", "linkers_at_zero", r.linkers_at_zero);
  for (const TissueSnapshot &s : r.snapshots) {
    const std::string g = snapshot_group(s.step) + "/tissue";
    f.group(g);
    write_topology(f, g, s.mesh);
    f.write(snapshot_group(s.step) + "/linker_nodes", s.linker_nodes);
    f.write(snapshot_group(s.step) + "/linker_polygons", s.linker_polygons);
  }
  write_counts(f, "/tissue", r.reconnections);
  write_cells(f, r.cells_at_zero);
  f.group("/linkers");
  write_linkers(f, "/linkers", r.linkers);
  if (r.pretreated) {
    const PretreatedState &p = *r.pretreated;
    f.group("/pretreated");
    f.write("/pretreated/positions", p.positions, {p.positions.size() / 3, 3});
    f.group("/pretreated/tissue");
    write_topology(f, "/pretreated/tissue", p.mesh);
    write_counts(f, "/pretreated/tissue", p.reconnections);
    f.group("/pretreated/linkers");
    write_linkers(f, "/pretreated/linkers", p.linkers);
  }
}

CompositeRecord read_composite(const h5::File &f)
{
  CompositeRecord r;
  read_columns(f, "/steps", r.rows, kRowReals);
  read_columns(f, "/steps", r.rows, kRowInts);
  r.pretreat_steps = f.read_attribute_int("/pretreatment", "steps_done");
  // Timings are informative only: files written before they were recorded resume without them.
  auto timing = [&](const char *name) { return f.has_attribute("/pretreatment", name) ? f.read_attribute_double("/pretreatment", name) : 0.0; };
  r.pretreat_step_seconds = timing("step_seconds");
  r.pretreat_sweep_seconds = timing("sweep_seconds");
  r.prerelax_seconds = timing("setup_seconds");
  read_columns(f, "/pretreatment", r.pretreatment, kSampleReals);
  read_columns(f, "/pretreatment", r.pretreatment, kSampleInts);

  r.mesh = read_topology(f, "/tissue");
  r.linkers_at_zero = f.read_attribute_int("/tissue", "linkers_at_zero");
  if (f.exists("/snapshots/steps"))
    for (std::int64_t step : f.read_ints("/snapshots/steps")) {
      const std::string g = snapshot_group(step);
      r.snapshots.push_back({step, read_topology(f, g + "/tissue"), f.read_ints(g + "/linker_nodes"), f.read_ints(g + "/linker_polygons")});
    }
  r.reconnections = read_counts(f, "/tissue");
  r.cells_at_zero = read_cells(f);
  r.linkers = read_linkers(f, "/linkers");
  if (f.exists("/pretreated"))
    r.pretreated = PretreatedState{f.read_doubles("/pretreated/positions"), read_topology(f, "/pretreated/tissue"),
                                   read_linkers(f, "/pretreated/linkers"), read_counts(f, "/pretreated/tissue")};
  return r;
}

} // namespace sf
