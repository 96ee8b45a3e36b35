#include "scene/scene_spec.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/error.hpp"

namespace sf {

namespace {
PetscErrorCode get_string(PetscOptionItems *PetscOptionsObject, const char *name, const char *help, std::string *value)
{
  char buf[PETSC_MAX_PATH_LEN];
  PetscBool set = PETSC_FALSE;
  PetscFunctionBeginUser;
  PetscCall(PetscOptionsString(name, help, "", value->c_str(), buf, sizeof buf, &set));
  if (set) *value = buf;
  PetscFunctionReturn(0);
}

template <class T> void require(bool ok, const char *option, T value, const char *rule)
{
  if (ok) return;
  std::ostringstream msg;
  msg << "invalid option " << option << " = " << value << ": " << rule;
  throw InputError(msg.str());
}
} // namespace

PetscErrorCode parse_scene_spec(MPI_Comm comm, SceneSpec *s)
{
  PetscInt seed = static_cast<PetscInt>(s->seed), check = s->relax.check_interval;
  PetscInt abort_step = s->abort_after_step;
  PetscInt count = s->cavities.count, nreal = s->realizations, first = s->first_realization;
  PetscBool resume = s->resume ? PETSC_TRUE : PETSC_FALSE, progress = s->progress ? PETSC_TRUE : PETSC_FALSE;
  const char *criteria[] = {"energy", "gradient"};
  PetscInt criterion = static_cast<PetscInt>(s->relax.criterion);
  PetscFunctionBeginUser;
  PetscOptionsBegin(comm, nullptr, "spherofiber scene options", "spherofiber");
  PetscCall(get_string(PetscOptionsObject, "-scene_name", "Name recorded in the output", &s->name));
  PetscCall(PetscOptionsInt("-seed", "Base random seed (network, cavities; realisation seeds derive from it)", "", seed, &seed, nullptr));
  PetscCall(PetscOptionsInt("-realizations", "Number of realisations of this scene (spread over MPI ranks)", "", nreal, &nreal, nullptr));
  PetscCall(PetscOptionsInt("-first_realization", "Index of the first realisation", "", first, &first, nullptr));
  PetscCall(get_string(PetscOptionsObject, "-output", "HDF5 output file (one per realisation: -rNNNN is appended when there are several)", &s->output));
  PetscCall(PetscOptionsBool("-resume", "Resume an unfinished output file and skip a finished one (false: start afresh)", "", resume, &resume, nullptr));
  PetscCall(PetscOptionsBool("-progress", "Print one line per strain step", "", progress, &progress, nullptr));
  PetscCall(PetscOptionsInt("-abort_after_step", "Testing aid: end the process abruptly right after writing this step, as a kill would", "", abort_step, &abort_step, nullptr));

  PetscCall(PetscOptionsReal("-box_side", "Box side L (multiple of 4); fixed layers at z = +-(L/2 - 1)", "", s->network.L, &s->network.L, nullptr));
  PetscCall(PetscOptionsReal("-network_p", "Bond retention probability p in (0, 1]", "", s->network.p, &s->network.p, nullptr));
  PetscCall(PetscOptionsReal("-network_ks", "Fiber stretching stiffness K_S (>= 0)", "", s->network.ks, &s->network.ks, nullptr));
  PetscCall(PetscOptionsReal("-network_kb", "Fiber bending stiffness K_B of (K_B/2)(1 + cos theta)^2 (>= 0)", "", s->network.kb, &s->network.kb, nullptr));
  PetscCall(get_string(PetscOptionsObject, "-network_ordering", "Node ordering for locality: nd (METIS nested dissection), natural, random", &s->network.ordering));
  PetscCall(get_string(PetscOptionsObject, "-network_read_lammps", "Read the network from a LAMMPS data file instead of building it", &s->network.read_lammps));
  PetscCall(get_string(PetscOptionsObject, "-network_write_lammps", "Write the network realisation as a LAMMPS data file", &s->network.write_lammps));

  PetscCall(PetscOptionsInt("-cavity_count", "Number of spherical cavities N_s (0: intact network; 1: centred)", "", count, &count, nullptr));
  PetscCall(PetscOptionsReal("-cavity_radius", "Cavity radius R", "", s->cavities.radius, &s->cavities.radius, nullptr));

  PetscCall(PetscOptionsReal("-shear_dgamma", "Shear strain increment (> 0)", "", s->shear.dgamma, &s->shear.dgamma, nullptr));
  PetscCall(PetscOptionsReal("-shear_gamma_max", "Final shear strain (>= 0)", "", s->shear.gamma_max, &s->shear.gamma_max, nullptr));

  PetscCall(PetscOptionsEList("-relax_criterion", "Stopping rule: energy (the paper's E_FB change test, plus any -tao_gatol) or gradient (-tao_gatol/-tao_grtol only)", "", criteria, 2, criteria[criterion], &criterion, nullptr));
  PetscCall(PetscOptionsInt("-relax_check_interval", "Iterations between E_FB checks of the energy criterion", "", check, &check, nullptr));
  PetscCall(PetscOptionsReal("-relax_energy_atol", "Energy criterion: |Delta E_FB| below this (E_0 units)", "", s->relax.energy_atol, &s->relax.energy_atol, nullptr));
  PetscCall(PetscOptionsReal("-relax_energy_rtol", "Energy criterion: or |Delta E_FB|/|E_FB| below this", "", s->relax.energy_rtol, &s->relax.energy_rtol, nullptr));
  PetscCall(PetscOptionsReal("-hessian_shift", "Add mu I to the Hessian of second-order solvers (regularises zero modes for direct factorisations)", "", s->relax.hessian_shift, &s->relax.hessian_shift, nullptr));
  PetscBool polish = s->relax.polish ? PETSC_TRUE : PETSC_FALSE;
  PetscCall(PetscOptionsBool("-relax_polish", "After the first solver, polish with a second one configured by -polish_tao_* (default nls, gatol 1e-8)", "", polish, &polish, nullptr));
  s->relax.polish = polish;
  PetscOptionsEnd();

  require(seed >= 0, "-seed", seed, "must be non-negative");
  s->seed = static_cast<std::uint64_t>(seed);
  s->realizations = static_cast<int>(nreal);
  s->first_realization = static_cast<int>(first);
  s->resume = resume;
  s->progress = progress;
  s->abort_after_step = static_cast<int>(abort_step);
  s->cavities.count = static_cast<int>(count);
  s->relax.check_interval = static_cast<int>(check);
  s->relax.criterion = static_cast<Criterion>(criterion);
  PetscFunctionReturn(0);
}

void validate_scene_spec(const SceneSpec &s)
{
  require(s.realizations >= 1, "-realizations", s.realizations, "must be at least 1");
  require(s.first_realization >= 0, "-first_realization", s.first_realization, "must be non-negative");
  require(!s.output.empty(), "-output", "\"\"", "must name a file");
  require(s.network.p > 0 && s.network.p <= 1, "-network_p", s.network.p, "must lie in (0, 1]");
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
  require(s.relax.check_interval >= 1, "-relax_check_interval", s.relax.check_interval, "must be at least 1");
  require(s.relax.energy_atol >= 0, "-relax_energy_atol", s.relax.energy_atol, "cannot be negative");
  require(s.relax.hessian_shift >= 0, "-hessian_shift", s.relax.hessian_shift, "cannot be negative");
  require(s.relax.energy_rtol >= 0, "-relax_energy_rtol", s.relax.energy_rtol, "cannot be negative");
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
