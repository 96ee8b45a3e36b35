#include "scene/scene_spec.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/error.hpp"
#include "core/options.hpp"
#include "core/rng.hpp"
#include "inclusion/spring_inclusion.hpp"

namespace sf {

namespace {
constexpr double kMaxShearSteps = 1e6;

// t >= 0 is a whole number, at least min_steps, of time steps -pretreat_dt (within 1e-6).
bool whole_steps(const SpheroidSpec &sph, double t, double min_steps)
{
  const double steps = t / sph.dt;
  return t >= 0 && std::round(steps) >= min_steps && std::abs(steps - std::round(steps)) <= 1e-6 * std::max(1.0, steps);
}

void validate_spheroids(const SceneSpec &s)
{
  const SpheroidSpec &sph = s.spheroids;
  require(s.cavities.count > 0, "-spheroids", "true", "needs cavities to fill (-cavity_count > 0)");
  validate_tissue_dynamics(sph);
  require(whole_steps(sph, sph.bulk_relax_time, 0), "-spheroid_bulk_relax_time", sph.bulk_relax_time, "must be a non-negative multiple of -pretreat_dt");
  require(whole_steps(sph, sph.prerelax_time, 0), "-spheroid_prerelax_time", sph.prerelax_time, "must be a non-negative multiple of -pretreat_dt");
  require(sph.fire_reconnect_interval >= 1, "-fire_reconnect_interval", sph.fire_reconnect_interval, "must be at least 1");
  require(sph.renewal_interval >= 1, "-linker_renewal_interval", sph.renewal_interval, "must be at least 1");
  require(sph.stage_max_iterations >= 1, "-stage_max_iterations", sph.stage_max_iterations, "must be at least 1");
  require(sph.progress_interval >= 1, "-stage_progress_interval", sph.progress_interval, "must be at least 1");
  require(sph.updates_per_solve >= 1, "-linker_updates_per_solve", sph.updates_per_solve, "must be at least 1");
  require(sph.linker_reach > 0, "-linker_reach", sph.linker_reach, "must be positive");
  require(sph.linker_target >= 0, "-linker_target", sph.linker_target, "cannot be negative");
}
} // namespace

PetscErrorCode parse_tissue_dynamics(PetscOptionItems *PetscOptionsObject, SpheroidSpec *sph)
{
  PetscInt rec_interval = sph->reconnect_interval;
  PetscFunctionBeginUser;
  PetscCall(PetscOptionsReal("-spheroid_s0", "Target shape index s0 (5.0 solid-like, 5.8 fluid-like)", "", sph->mechanics.s0, &sph->mechanics.s0, nullptr));
  PetscCall(PetscOptionsReal("-spheroid_kv", "Cell volume stiffness K_V (>= 0)", "", sph->mechanics.k_v, &sph->mechanics.k_v, nullptr));
  PetscCall(PetscOptionsReal("-spheroid_ka", "Cell area stiffness K_A (>= 0)", "", sph->mechanics.k_a, &sph->mechanics.k_a, nullptr));
  PetscCall(PetscOptionsReal("-spheroid_gamma", "Boundary-face tension Gamma (>= 0)", "", sph->mechanics.gamma, &sph->mechanics.gamma, nullptr));
  PetscCall(PetscOptionsReal("-pretreat_time", "Overdamped pretreatment before contraction (t0, a multiple of -pretreat_dt; 0: none); spherofiber-spheroid: the time simulated (> 0)", "", sph->pretreat_time, &sph->pretreat_time, nullptr));
  PetscCall(PetscOptionsReal("-pretreat_dt", "Overdamped forward-Euler time step (t0; spherofiber-spheroid -spheroid_integrator_ts: the first step of each stretch between sweeps)", "", sph->dt, &sph->dt, nullptr));
  PetscCall(PetscOptionsReal("-pretreat_record_interval", "Time between recorded samples and progress lines (t0, a multiple of -pretreat_dt)", "", sph->record_interval, &sph->record_interval, nullptr));
  PetscCall(PetscOptionsInt("-pretreat_reconnect_interval", "Overdamped steps between reconnection sweeps", "", rec_interval, &rec_interval, nullptr));
  PetscCall(PetscOptionsReal("-reconnect_threshold", "Edges (and triangles with a side) shorter than this reconnect", "", sph->reconnection.threshold, &sph->reconnection.threshold, nullptr));
  PetscCall(PetscOptionsReal("-reconnect_new_length_factor", "New edges and triangle sides get this factor times the threshold (> 1)", "", sph->reconnection.new_length_factor, &sph->reconnection.new_length_factor, nullptr));
  sph->reconnect_interval = static_cast<int>(rec_interval);
  PetscFunctionReturn(0);
}

void validate_tissue_dynamics(const SpheroidSpec &sph)
{
  require(sph.mechanics.s0 > 0, "-spheroid_s0", sph.mechanics.s0, "must be positive");
  require(sph.mechanics.k_v >= 0, "-spheroid_kv", sph.mechanics.k_v, "a stiffness cannot be negative");
  require(sph.mechanics.k_a >= 0, "-spheroid_ka", sph.mechanics.k_a, "a stiffness cannot be negative");
  require(sph.mechanics.gamma >= 0, "-spheroid_gamma", sph.mechanics.gamma, "a tension cannot be negative");
  require(sph.dt > 0, "-pretreat_dt", sph.dt, "must be positive");
  require(whole_steps(sph, sph.pretreat_time, 0), "-pretreat_time", sph.pretreat_time, "must be a non-negative multiple of -pretreat_dt");
  require(whole_steps(sph, sph.record_interval, 1), "-pretreat_record_interval", sph.record_interval, "must be a positive multiple of -pretreat_dt");
  require(sph.reconnect_interval >= 1, "-pretreat_reconnect_interval", sph.reconnect_interval, "must be at least 1");
  require(sph.reconnection.threshold > 0, "-reconnect_threshold", sph.reconnection.threshold, "must be positive");
  require(sph.reconnection.new_length_factor > 1, "-reconnect_new_length_factor", sph.reconnection.new_length_factor, "must exceed 1");
}

PetscErrorCode parse_scene_spec(MPI_Comm comm, SceneSpec *s)
{
  std::string seed = std::to_string(s->seed);
  PetscInt check = s->relax.check_interval;
  PetscInt abort_step = s->abort_after_step;
  PetscInt count = s->cavities.count, nreal = s->realizations, first = s->first_realization;
  PetscBool print = s->print_options ? PETSC_TRUE : PETSC_FALSE;
  PetscBool resume = s->resume ? PETSC_TRUE : PETSC_FALSE, progress = s->progress ? PETSC_TRUE : PETSC_FALSE;
  const char *criteria[] = {"energy", "gradient", "force"};
  PetscInt min_its = s->relax.min_iterations, nlinkers = s->linkers.count;
  PetscBool active = s->linkers.active ? PETSC_TRUE : PETSC_FALSE;
  PetscInt criterion = static_cast<PetscInt>(s->relax.criterion);
  const char *sources[] = {"voronoi", "bulk"};
  PetscInt source = static_cast<PetscInt>(s->spheroids.source);
  SpheroidSpec &sph = s->spheroids;
  PetscBool spheroids = sph.enabled ? PETSC_TRUE : PETSC_FALSE;
  PetscBool renew = sph.renewal ? PETSC_TRUE : PETSC_FALSE;
  PetscInt fire_rec = sph.fire_reconnect_interval, renewal = sph.renewal_interval;
  PetscInt target = sph.linker_target, per_solve = sph.updates_per_solve;
  PetscInt stage_max = static_cast<PetscInt>(sph.stage_max_iterations), progress_every = sph.progress_interval;
  PetscFunctionBeginUser;
  PetscOptionsBegin(comm, nullptr, "spherofiber scene options", "spherofiber");
  PetscCall(get_string(PetscOptionsObject, "-scene_name", "Name recorded in the output", &s->name));
  PetscCall(get_string(PetscOptionsObject, "-seed", "Base random seed, an integer in [0, 2^64) (network, cavities; realisation seeds derive from it)", &seed));
  PetscCall(PetscOptionsInt("-realizations", "Number of realisations of this scene (spread over MPI ranks)", "", nreal, &nreal, nullptr));
  PetscCall(PetscOptionsInt("-first_realization", "Index of the first realisation", "", first, &first, nullptr));
  // One more slot than the range holds, so that a list too long for it is seen (PETSc drops the rest).
  std::vector<PetscInt> skips(static_cast<std::size_t>(std::max<PetscInt>(nreal, 0)) + 1);
  PetscInt nskip = static_cast<PetscInt>(skips.size());
  PetscBool skip_set = PETSC_FALSE;
  PetscCall(PetscOptionsIntArray("-skip_realizations", "Realisation indices of the range not to run, e.g. 0,3,7 (the ensemble jobs pass those whose summaries are stored already)", "", skips.data(), &nskip, &skip_set));
  if (skip_set) s->skip_realizations.assign(skips.begin(), skips.begin() + nskip);
  PetscCall(PetscOptionsBool("-print_options", "Print the options a run would record (the options files expanded) and exit without running", "", print, &print, nullptr));
  PetscCall(get_string(PetscOptionsObject, "-output", "HDF5 output file (one per realisation: -rNNNN is appended when there are several)", &s->output));
  PetscCall(PetscOptionsBool("-resume", "Resume an unfinished output file and skip a finished one (false: start afresh)", "", resume, &resume, nullptr));
  PetscCall(PetscOptionsBool("-progress", "Print one line per strain step", "", progress, &progress, nullptr));
  PetscReal snapshots[64];
  PetscInt nsnap = 64;
  PetscBool snap_set = PETSC_FALSE;
  PetscCall(PetscOptionsRealArray("-snapshot_strains", "Keep the relaxed configuration (and, for composites, the tissue and linkers) at these strains, e.g. 0,0.1,0.5", "", snapshots, &nsnap, &snap_set));
  if (snap_set) s->snapshot_strains.assign(snapshots, snapshots + nsnap);
  PetscCall(PetscOptionsInt("-abort_after_step", "Testing aid: end the process abruptly right after writing this step, as a kill would", "", abort_step, &abort_step, nullptr));

  PetscCall(PetscOptionsReal("-box_side", "Box side L (multiple of 4); fixed layers at z = +-(L/2 - 1)", "", s->network.L, &s->network.L, nullptr));
  PetscCall(PetscOptionsReal("-network_p", "Bond retention probability p in (0, 1]", "", s->network.p, &s->network.p, nullptr));
  PetscCall(PetscOptionsReal("-network_ks", "Fiber stretching stiffness K_S (>= 0)", "", s->network.ks, &s->network.ks, nullptr));
  PetscCall(PetscOptionsReal("-network_kb", "Fiber bending stiffness K_B of (K_B/2)(1 + cos theta)^2 (>= 0)", "", s->network.kb, &s->network.kb, nullptr));
  const char *constructions[] = {construction_name(FiberConstruction::Literal), construction_name(FiberConstruction::CutEveryFiber),
                                 construction_name(FiberConstruction::LoopCut)};
  PetscInt construction = static_cast<PetscInt>(s->network.construction);
  PetscCall(PetscOptionsEList("-network_construction",
                              "Fiber lines besides dilution: literal (none cut), cut_every_fiber (each lattice line cut at one random bond), "
                              "loop_cut (the authors' generator: lattice periodic in x, y, z; each line left complete loses one random bond); "
                              "a network read with -network_read_lammps is taken as it is",
                              "", constructions, 3, constructions[construction], &construction, nullptr));
  s->network.construction = static_cast<FiberConstruction>(construction);
  const char *orders[] = {"lattice_first", "cavities_first"};
  PetscInt order = s->network.loop_cut_cavities_first ? 1 : 0;
  PetscCall(PetscOptionsEList("-network_loop_cut_order",
                              "loop_cut: lattice_first (loops found on the whole lattice, then cavities carved: voided scenes share every other bond "
                              "with the intact one) or cavities_first (as the authors' generator: a line through a cavity has an end)",
                              "", orders, 2, orders[order], &order, nullptr));
  s->network.loop_cut_cavities_first = order == 1;
  PetscCall(get_string(PetscOptionsObject, "-network_ordering", "Node ordering for locality: nd (METIS nested dissection), natural, random", &s->network.ordering));
  PetscCall(get_string(PetscOptionsObject, "-network_read_lammps", "Read the network from a LAMMPS data file instead of building it", &s->network.read_lammps));
  PetscCall(get_string(PetscOptionsObject, "-network_write_lammps", "Write the network realisation as a LAMMPS data file", &s->network.write_lammps));

  PetscCall(PetscOptionsInt("-cavity_count", "Number of spherical cavities N_s (0: intact network; 1: centred)", "", count, &count, nullptr));
  PetscCall(PetscOptionsReal("-cavity_radius", "Cavity radius R", "", s->cavities.radius, &s->cavities.radius, nullptr));
  PetscBool packed = s->cavities.packed ? PETSC_TRUE : PETSC_FALSE;
  PetscCall(PetscOptionsBool("-cavity_packed", "Place -cavity_count = k^3 cavities on a cubic grid centred in the box, centre spacing 2R (1 + 1e-3): close packed", "", packed, &packed, nullptr));
  s->cavities.packed = packed;

  PetscCall(PetscOptionsReal("-shear_dgamma", "Shear strain increment (> 0)", "", s->shear.dgamma, &s->shear.dgamma, nullptr));
  PetscCall(PetscOptionsReal("-shear_gamma_max", "Final shear strain (>= 0)", "", s->shear.gamma_max, &s->shear.gamma_max, nullptr));

  PetscCall(PetscOptionsEList("-relax_criterion", "Stopping rule: energy (the paper's E_FB change test, plus any -tao_gatol), gradient (-tao_gatol/-tao_grtol only) or force (sum of squared forces, toy control)", "", criteria, 3, criteria[criterion], &criterion, nullptr));
  PetscCall(PetscOptionsInt("-relax_check_interval", "Iterations between E_FB checks of the energy criterion", "", check, &check, nullptr));
  PetscCall(PetscOptionsReal("-relax_energy_atol", "Energy criterion: |Delta E_FB| below this (E_0 units)", "", s->relax.energy_atol, &s->relax.energy_atol, nullptr));
  PetscCall(PetscOptionsReal("-relax_energy_rtol", "Energy criterion: or |Delta E_FB|/|E_FB| below this", "", s->relax.energy_rtol, &s->relax.energy_rtol, nullptr));
  PetscCall(PetscOptionsReal("-hessian_shift", "Add mu I to the Hessian of second-order solvers (regularises zero modes for direct factorisations)", "", s->relax.hessian_shift, &s->relax.hessian_shift, nullptr));
  PetscBool polish = s->relax.polish ? PETSC_TRUE : PETSC_FALSE;
  PetscCall(PetscOptionsBool("-relax_polish", "After the first solver, polish with a second one configured by -polish_tao_* (default nls, gatol 1e-8)", "", polish, &polish, nullptr));
  s->relax.polish = polish;
  PetscBool certify = s->relax.certify ? PETSC_TRUE : PETSC_FALSE;
  PetscCall(PetscOptionsBool("-relax_certify", "After each solve, find the smallest eps in 1e-10, 1e-9, ... with H + eps I positive definite (CHOLMOD): lambda_min(H) > -eps, column curvature_bound", "", certify, &certify, nullptr));
  s->relax.certify = certify;
  PetscBool local_power = s->relax.fire_local_power ? PETSC_TRUE : PETSC_FALSE;
  PetscCall(PetscOptionsBool("-relax_fire_local_power", "The scene's default of FIRE's -tao_fire_local_power (power test per node; for kinked vertex-model objectives); unlike the TAO option it is never unused under another solver", "", local_power, &local_power, nullptr));
  s->relax.fire_local_power = local_power;
  PetscCall(PetscOptionsReal("-relax_force_sq_atol", "Force criterion: sum of squared force components over free nodes below this", "", s->relax.force_sq_atol, &s->relax.force_sq_atol, nullptr));
  PetscCall(PetscOptionsInt("-relax_min_iterations", "No stopping rule is tested before this many iterations", "", min_its, &min_its, nullptr));

  PetscCall(get_string(PetscOptionsObject, "-inclusion_type", "Spring-network inclusion filling each cavity: none, floppy or rigid (toy control)", &s->inclusion.type));
  PetscCall(PetscOptionsReal("-inclusion_k", "Inclusion spring stiffness K_I (>= 0)", "", s->inclusion.k, &s->inclusion.k, nullptr));
  PetscCall(PetscOptionsReal("-inclusion_floppy_z", "Target connectivity z_I = 2 N_b / N_n of the floppy inclusion", "", s->inclusion.floppy_z, &s->inclusion.floppy_z, nullptr));

  PetscCall(PetscOptionsInt("-linker_count", "Permanent linkers between cavity-boundary fiber nodes and inclusion nodes", "", nlinkers, &nlinkers, nullptr));
  PetscCall(PetscOptionsReal("-linker_k", "Linker stiffness K_LS (>= 0)", "", s->linkers.k, &s->linkers.k, nullptr));
  PetscCall(PetscOptionsBool("-linker_active", "Shorten linker rest lengths while relaxing (composite: gamma = 0 and shear stages; toy control: gamma = 0 only)", "", active, &active, nullptr));
  ContractionRule &rule = s->linkers.contraction;
  PetscCall(PetscOptionsReal("-linker_aim_length", "Active contraction: final rest length l_aim", "", rule.aim, &rule.aim, nullptr));
  PetscCall(PetscOptionsReal("-linker_q", "Active contraction: l0 <- l_aim + q (l0 - l_aim) per FIRE iteration, q in (0, 1)", "", rule.q, &rule.q, nullptr));
  PetscCall(PetscOptionsReal("-linker_stop_tolerance", "Active contraction ends once l0 <= l_aim + this", "", rule.stop_tolerance, &rule.stop_tolerance, nullptr));
  PetscCall(PetscOptionsReal("-linker_pause_stretch", "Active contraction pauses while |l - l0| exceeds this", "", rule.pause_stretch, &rule.pause_stretch, nullptr));

  PetscCall(PetscOptionsBool("-spheroids", "Fill each cavity with a vertex-model spheroid joined by dynamic linkers (composite scene)", "", spheroids, &spheroids, nullptr));
  PetscCall(parse_tissue_dynamics(PetscOptionsObject, &sph));
  PetscCall(PetscOptionsEList("-spheroid_source", "Cells of each spheroid: voronoi (cut from an unrelaxed Voronoi tissue) or bulk (cut from a periodic bulk tissue relaxed for -spheroid_bulk_relax_time)", "", sources, 2, sources[source], &source, nullptr));
  PetscCall(PetscOptionsReal("-spheroid_bulk_relax_time", "Source bulk: overdamped dynamics with reconnections of each spheroid's bulk tissue before the cut (t0, a multiple of -pretreat_dt; 0: none)", "", sph.bulk_relax_time, &sph.bulk_relax_time, nullptr));
  PetscCall(PetscOptionsReal("-spheroid_prerelax_time", "Standalone overdamped dynamics of each cut spheroid (with reconnections) before it is linked to the network (t0, a multiple of -pretreat_dt; 0: none)", "", sph.prerelax_time, &sph.prerelax_time, nullptr));
  PetscCall(PetscOptionsInt("-fire_reconnect_interval", "FIRE iterations between reconnection sweeps while active shortening goes on", "", fire_rec, &fire_rec, nullptr));
  PetscCall(PetscOptionsInt("-linker_renewal_interval", "FIRE iterations between linker validity checks and re-pairing", "", renewal, &renewal, nullptr));
  PetscCall(PetscOptionsBool("-linker_renewal", "Check linker validity and re-pair during relaxation stages (false, with -linker_active false, fixes the objective of a stage: solver studies)", "", renew, &renew, nullptr));
  PetscCall(PetscOptionsInt("-stage_max_iterations", "FIRE iterations one composite stage may take over all its restarts (then it ends unconverged)", "", stage_max, &stage_max, nullptr));
  PetscCall(PetscOptionsInt("-stage_progress_interval", "FIRE iterations between progress lines within a composite stage", "", progress_every, &progress_every, nullptr));
  PetscCall(PetscOptionsInt("-linker_updates_per_solve", "Solvers other than FIRE: contraction updates applied between two solves", "", per_solve, &per_solve, nullptr));
  PetscCall(PetscOptionsReal("-linker_reach", "A boundary fiber node proposes exterior polygons whose centroid is within this distance", "", sph.linker_reach, &sph.linker_reach, nullptr));
  PetscCall(get_string(PetscOptionsObject, "-pretreated_from", "Skip the pretreatment: start from the pretreated state kept in this composite run's file (same seed and realisation; the -rNNNN suffix is added as for -output)", &sph.pretreated_from));
  PetscCall(PetscOptionsInt("-linker_target", "Target linker number N_LS^tar (0: 80 per R = 4.77 spheroid surface area)", "", target, &target, nullptr));
  PetscOptionsEnd();
  sph.enabled = spheroids;
  sph.source = static_cast<SpheroidSource>(source);
  sph.fire_reconnect_interval = static_cast<int>(fire_rec);
  sph.renewal_interval = static_cast<int>(renewal);
  sph.renewal = renew;
  sph.linker_target = static_cast<int>(target);
  sph.updates_per_solve = static_cast<int>(per_solve);
  sph.stage_max_iterations = static_cast<long>(stage_max);
  sph.progress_interval = static_cast<int>(progress_every);

  s->seed = parse_seed(seed);
  s->realizations = static_cast<int>(nreal);
  s->first_realization = static_cast<int>(first);
  s->print_options = print;
  s->resume = resume;
  s->progress = progress;
  s->abort_after_step = static_cast<int>(abort_step);
  s->cavities.count = static_cast<int>(count);
  s->relax.check_interval = static_cast<int>(check);
  s->relax.criterion = static_cast<Criterion>(criterion);
  s->relax.min_iterations = static_cast<int>(min_its);
  s->linkers.count = static_cast<int>(nlinkers);
  s->linkers.active = active;
  PetscFunctionReturn(0);
}

void validate_scene_spec(const SceneSpec &s)
{
  require(s.realizations >= 1, "-realizations", s.realizations, "must be at least 1");
  require(s.first_realization >= 0, "-first_realization", s.first_realization, "must be non-negative");
  require(s.skip_realizations.size() <= static_cast<std::size_t>(s.realizations), "-skip_realizations", s.skip_realizations.size(),
          "lists more indices than -realizations runs");
  for (int index : s.skip_realizations)
    require(index >= s.first_realization && index < s.first_realization + s.realizations, "-skip_realizations", index,
            "must lie in the range -first_realization, ..., -first_realization + -realizations - 1");
  require(!s.output.empty(), "-output", "\"\"", "must name a file");
  require(s.network.p > 0 && s.network.p <= 1, "-network_p", s.network.p, "must lie in (0, 1]");
  require(!s.network.loop_cut_cavities_first || s.network.construction == FiberConstruction::LoopCut, "-network_loop_cut_order",
          "cavities_first", "needs -network_construction loop_cut");
  require(s.network.ks >= 0, "-network_ks", s.network.ks, "a stiffness cannot be negative");
  require(s.network.kb >= 0, "-network_kb", s.network.kb, "a stiffness cannot be negative");
  require(s.network.L >= 8 && std::fmod(s.network.L, 4.0) == 0.0, "-box_side", s.network.L,
          "must be a multiple of 4 (FCC sites at odd coordinates wrap with period L) and at least 8");
  require(s.cavities.count >= 0, "-cavity_count", s.cavities.count, "cannot be negative");
  if (s.cavities.count > 0) {
    require(s.cavities.radius > 0, "-cavity_radius", s.cavities.radius, "must be positive");
    const double half_h = 0.5 * (s.network.L - 2.0);
    std::ostringstream rule;
    rule << "does not fit the box: each cavity centre must lie at least 2R from the fixed layers at z = +-" << half_h
         << ", so R <= " << 0.5 * half_h;
    require(2.0 * s.cavities.radius <= half_h, "-cavity_radius", s.cavities.radius, rule.str().c_str());
  }
  require(s.shear.dgamma > 0, "-shear_dgamma", s.shear.dgamma, "must be positive");
  require(s.shear.gamma_max >= 0, "-shear_gamma_max", s.shear.gamma_max, "cannot be negative");
  // Each step is a relaxation and a row of the run file: a million is already years of work.
  require(std::isfinite(s.shear.dgamma) && std::isfinite(s.shear.gamma_max) && s.shear.gamma_max / s.shear.dgamma <= kMaxShearSteps,
          "-shear_gamma_max", s.shear.gamma_max, "with this -shear_dgamma gives more than 10^6 strain steps (gamma_max / dgamma); use fewer");
  for (double g : s.snapshot_strains) {
    const double k = g / s.shear.dgamma;
    require(g >= 0 && g <= s.shear.gamma_max + 1e-9 && std::abs(k - std::round(k)) < 1e-6, "-snapshot_strains", g,
            "each must be one of the protocol's strains 0, dgamma, ..., gamma_max");
  }
  require(s.relax.check_interval >= 1, "-relax_check_interval", s.relax.check_interval, "must be at least 1");
  require(s.relax.energy_atol >= 0, "-relax_energy_atol", s.relax.energy_atol, "cannot be negative");
  require(s.relax.hessian_shift >= 0, "-hessian_shift", s.relax.hessian_shift, "cannot be negative");
  require(s.relax.energy_rtol >= 0, "-relax_energy_rtol", s.relax.energy_rtol, "cannot be negative");
  require(s.relax.force_sq_atol > 0, "-relax_force_sq_atol", s.relax.force_sq_atol, "must be positive");
  require(s.relax.min_iterations >= 0, "-relax_min_iterations", s.relax.min_iterations, "cannot be negative");
  const InclusionType inclusion = parse_inclusion_type(s.inclusion.type);
  if (s.spheroids.enabled) validate_spheroids(s);
  if (inclusion == InclusionType::None && !s.spheroids.enabled) return;
  if (inclusion != InclusionType::None) {
    require(s.cavities.count > 0, "-inclusion_type", s.inclusion.type, "needs cavities to fill (-cavity_count > 0)");
    require(!s.spheroids.enabled, "-inclusion_type", s.inclusion.type, "and -spheroids both fill the cavities: choose one");
  }
  require(s.inclusion.k >= 0, "-inclusion_k", s.inclusion.k, "a stiffness cannot be negative");
  require(s.inclusion.floppy_z > 0, "-inclusion_floppy_z", s.inclusion.floppy_z, "must be positive");
  require(s.linkers.count >= 0, "-linker_count", s.linkers.count, "cannot be negative");
  require(s.linkers.k >= 0, "-linker_k", s.linkers.k, "a stiffness cannot be negative");
  const ContractionRule &rule = s.linkers.contraction;
  require(rule.aim >= 0, "-linker_aim_length", rule.aim, "cannot be negative");
  require(rule.q > 0 && rule.q < 1, "-linker_q", rule.q, "must lie in (0, 1)");
  require(rule.stop_tolerance > 0, "-linker_stop_tolerance", rule.stop_tolerance, "must be positive");
  require(rule.pause_stretch > 0, "-linker_pause_stretch", rule.pause_stretch, "must be positive");
}

bool skips_realization(const SceneSpec &spec, int index)
{
  return std::find(spec.skip_realizations.begin(), spec.skip_realizations.end(), index) != spec.skip_realizations.end();
}

std::string realization_output(const SceneSpec &spec, int index)
{
  if (spec.realizations == 1 && spec.first_realization == 0) return spec.output;
  std::string base = spec.output, ext;
  const auto dot = base.rfind('.');
  if (dot != std::string::npos && base.find('/', dot) == std::string::npos) {
    ext = base.substr(dot);
    base.resize(dot);
  }
  char suffix[32];
  std::snprintf(suffix, sizeof suffix, "-r%04d", index);
  return base + suffix + ext;
}

} // namespace sf
