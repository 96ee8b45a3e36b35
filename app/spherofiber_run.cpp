// spherofiber-run: runs the realisations of one scene described by PETSc options
// (usually -options_file options/<scene>.opts). Realisations are handed to the MPI ranks one at a
// time as they become free (RealizationQueue), each solved on PETSC_COMM_SELF.
#include <petscsys.h>

#include <exception>
#include <stdexcept>
#include <string>

#include "core/app_main.hpp"
#include "core/build_revision.hpp"
#include "core/error.hpp"
#include "core/options.hpp"
#include "core/realization_queue.hpp"
#include "protocol/composite_run.hpp"
#include "protocol/shear_run.hpp"
#include "solve/solver_types.hpp"
#include "solve/relaxer.hpp"

static const char help[] =
  "spherofiber-run: quasi-static shear of fiber-network scenes (intact, voided, and the toy\n"
  "control: a spring-network inclusion joined by permanent, optionally contracting linkers) and of\n"
  "the composite (-spheroids: vertex-model spheroids in the cavities, dynamic linkers, pretreatment).\n"
  "Usage: mpiexec -n N spherofiber-run -options_file options/intact.opts [-option value ...]\n"
  "Solver: -tao_type fire (default) | snewton | nls | ntr | bnls | bqnls | lmvm | bncg, with -tao_*\n"
  "options; -relax_certify bounds the lowest Hessian eigenvalue of every relaxed state.\n"
  "Every option not used by the run is an error.\n\n";

static PetscErrorCode run()
{
  PetscMPIInt rank;
  PetscFunctionBeginUser;
  PetscCallMPI(MPI_Comm_rank(PETSC_COMM_WORLD, &rank));
  PetscCall(sf::RegisterSolverTypes());
  sf::SceneSpec spec;
  PetscCall(sf::parse_scene_spec(PETSC_COMM_WORLD, &spec));
  PetscBool help_requested;
  PetscCall(PetscOptionsHasHelp(nullptr, &help_requested));
  if (help_requested) {
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "spherofiber-run built from %s\n", sf::build_revision()));
    Tao tao; // lists the -tao_* options of the selected solver
    PetscCall(TaoCreate(PETSC_COMM_WORLD, &tao));
    PetscCall(TaoSetType(tao, "fire"));
    PetscCall(TaoSetFromOptions(tao));
    PetscCall(TaoDestroy(&tao));
    PetscFunctionReturn(0);
  }
  sf::validate_scene_spec(spec);
  if (spec.print_options) { // what the run would record, for the jobs to compare with stored summaries
    PetscCall(PetscOptionsClearValue(nullptr, "-print_options"));
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "%s\n", sf::all_options().c_str()));
    PetscFunctionReturn(0);
  }

  // A realisation that fails at run time (a non-finite energy, a solver or file error) is
  // reported and the rank goes on with its other realisations; the program then exits non-zero
  // naming the failures. Bad input stops everything, before anything is written.
  // Every output of the run is checked on every rank before any work starts, so that a bad one
  // stops all ranks alike.
  for (int index = spec.first_realization; index < spec.first_realization + spec.realizations; ++index)
    if (!sf::skips_realization(spec, index)) sf::check_realization_output(spec, index);

  bool checked = false;
  std::string failed;
  sf::RealizationQueue queue(PETSC_COMM_WORLD, spec.first_realization, spec.realizations);
  for (int index; queue.next(&index);) {
    if (sf::skips_realization(spec, index)) {
      PetscCall(PetscPrintf(PETSC_COMM_SELF, "[%s] realisation %d skipped (-skip_realizations)\n", sf::realization_output(spec, index).c_str(), index));
      continue;
    }
    sf::RealizationOutcome outcome;
    auto check_once = [&]() -> PetscErrorCode {
      PetscFunctionBeginUser;
      if (!checked) PetscCall(sf::check_unused_options());
      checked = true;
      PetscFunctionReturn(0);
    };
    PetscErrorCode status;
    try {
      status = spec.spheroids.enabled ? sf::run_composite_realization(spec, index, check_once, &outcome)
                                      : sf::run_shear_realization(spec, index, check_once, &outcome);
    } catch (const sf::InputError &) {
      throw;
    } catch (const std::exception &e) {
      PetscCall(PetscFPrintf(PETSC_COMM_SELF, stderr, "[%s] realisation %d failed: %s\n", outcome.path.c_str(), index, e.what()));
      status = PETSC_ERR_LIB;
    }
    if (status != 0) {
      PetscCall(PetscFPrintf(PETSC_COMM_SELF, stderr, "[%s] realisation %d FAILED (PETSc error %d, trace above); going on\n",
                             outcome.path.c_str(), index, static_cast<int>(status)));
      failed += " " + std::to_string(index);
    } else if (outcome.skipped) PetscCall(PetscPrintf(PETSC_COMM_SELF, "[%s] already complete, skipped\n", outcome.path.c_str()));
    else if (outcome.unconverged)
      PetscCall(PetscPrintf(PETSC_COMM_SELF, "[%s] finished; %d step(s) stopped without converging (see /steps/reason)\n",
                            outcome.path.c_str(), outcome.unconverged));
  }
  if (!failed.empty()) throw std::runtime_error("rank " + std::to_string(rank) + ": realisation(s)" + failed + " failed (see above); the others finished");
  PetscFunctionReturn(0);
}

int main(int argc, char **argv) { return sf::run_petsc_program(argc, argv, "spherofiber-run", help, run); }
