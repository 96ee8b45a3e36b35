#pragma once
// Everything a run is made of, parsed from the PETSc options database and validated
// before anything is built or written.
#include <petscsys.h>

#include <cstdint>
#include <string>
#include <vector>

#include "interface/active_contraction.hpp"
#include "network/fcc_builder.hpp"
#include "solve/relax_spec.hpp"
#include "tissue/cell_observables.hpp"
#include "tissue/reconnection.hpp"

namespace sf {

struct NetworkSpec {
  double L = 32.0;
  double p = 0.91;
  double ks = 10.0;
  double kb = 0.001;
  std::string ordering = "nd";
  // How lattice lines are cut besides dilution; the authors' loop cut reproduces the paper's p, z
  // and intact modulus together (docs/network.md, "The readings compared").
  FiberConstruction construction = FiberConstruction::LoopCut;
  bool loop_cut_cavities_first = false; // loop_cut only: find the loops after carving (a line through a cavity has an end)
  std::string read_lammps;  // read the network from this LAMMPS data file instead of building it
  std::string write_lammps; // write the built network (reference state) to this file
};

struct CavitySpec {
  int count = 0;
  double radius = 4.77;
  bool packed = false; // k^3 cavities on a touching cubic grid instead of random placement
};

struct ShearSpec {
  double dgamma = 0.005;
  double gamma_max = 0.5;
};


// Fixed-topology spring-network inclusion filling each cavity (toy control).
struct InclusionSpec {
  std::string type = "none"; // none | floppy | rigid
  double k = 10.0;           // K_I
  double floppy_z = 4.0;     // target z_I of the floppy inclusion
};

// Permanent linkers between cavity-boundary fiber nodes and inclusion nodes (toy control).
struct LinkerSpec {
  int count = 80;
  double k = 1.0;            // K_LS
  bool active = false;       // contract the rest lengths during the gamma = 0 relaxation
  ContractionRule contraction;
};

// Where the spheroids' cells come from (lib/scene/spheroid_tissue.hpp).
enum class SpheroidSource { Voronoi, Bulk };

// Vertex-model spheroids filling the cavities, joined to the network by dynamic linkers
// (the paper's composite scenes; docs/composite.md).
struct SpheroidSpec {
  bool enabled = false;
  CellMechanics mechanics;        // s0 = 5.0 solid-like, 5.8 fluid-like
  SpheroidSource source = SpheroidSource::Voronoi;
  double bulk_relax_time = 100;   // t0 of dynamics of the periodic bulk tissue before the cut (source bulk)
  double prerelax_time = 100;     // t0 of standalone dynamics of the cut spheroid before linking
  double pretreat_time = 600;     // t0 of overdamped dynamics before contraction
  double dt = 0.005;              // overdamped time step (t0)
  double record_interval = 10;    // t0 between pretreatment samples
  int reconnect_interval = 10;    // overdamped steps between reconnection sweeps
  ReconnectionSpec reconnection;
  int fire_reconnect_interval = 1000; // FIRE iterations between sweeps while shortening goes on
  long stage_max_iterations = 2000000; // FIRE iterations of one stage, over its restarts
  int progress_interval = 10000;      // FIRE iterations between progress lines within a stage
  int renewal_interval = 100;         // FIRE iterations between linker validity checks
  bool renewal = true;                // false: the linker set is frozen in relaxation stages
  int updates_per_solve = 100;        // other solvers: contraction updates between solves
  double linker_reach = 2.0;          // a node proposes polygons within this distance
  int linker_target = 0;              // N_LS^tar; 0: round(80 sum R^2 / 4.77^2)
  std::string pretreated_from;        // start from this run's pretreated state (same realisation)
};

struct SceneSpec {
  std::string name = "intact";
  std::uint64_t seed = 1;
  int realizations = 1;
  int first_realization = 0;
  std::vector<int> skip_realizations; // indices of the range not to run (summarised already)
  bool print_options = false;         // print the options a run would record, run nothing
  std::string output = "spherofiber.h5";
  bool resume = true;
  bool progress = true;
  int abort_after_step = -1; // testing aid: terminate abruptly after writing this step
  std::vector<double> snapshot_strains; // relaxed configurations kept at these strains
  NetworkSpec network;
  CavitySpec cavities;
  ShearSpec shear;
  RelaxSpec relax;
  InclusionSpec inclusion;
  LinkerSpec linkers;
  SpheroidSpec spheroids;
};

// Reads the options (with -help texts). Throws InputError for invalid values, naming the option.
PetscErrorCode parse_scene_spec(MPI_Comm comm, SceneSpec *spec);
void validate_scene_spec(const SceneSpec &spec);

// The vertex-model tissue's overdamped dynamics with reconnections, as spherofiber-run (composite)
// and spherofiber-spheroid both read them: -spheroid_{s0,kv,ka,gamma}, -pretreat_{time,dt,
// record_interval,reconnect_interval} and -reconnect_{threshold,new_length_factor}, into
// sph->mechanics, pretreat_time, dt, record_interval, reconnect_interval and reconnection (whose
// values on entry are the defaults). Called between PetscOptionsBegin and PetscOptionsEnd.
PetscErrorCode parse_tissue_dynamics(PetscOptionItems *PetscOptionsObject, SpheroidSpec *sph);
// Throws InputError naming the first of those options whose value is invalid.
void validate_tissue_dynamics(const SpheroidSpec &sph);
// Output file of realisation `index` ("out.h5" -> "out-r0003.h5" when there are several).
std::string realization_output(const SceneSpec &spec, int index);
// Whether -skip_realizations names the realisation.
bool skips_realization(const SceneSpec &spec, int index);

} // namespace sf
