#pragma once
// Relaxes an Energy with a TAO solver chosen at run time (-tao_type fire | nls | ntr | bnls
// | bqnls | lmvm | bncg ...), stopping by the paper's E_FB criterion or by gradient norms.
#include <petsctao.h>

#include <functional>
#include <limits>
#include <string>

#include "energy/energy.hpp"
#include "solve/relax_spec.hpp"
#include "solve/shifted_cholesky.hpp"

namespace sf {

struct RelaxStats {
  PetscInt iterations = 0;        // first stage
  PetscInt polish_iterations = 0; // second (polish) stage, if any
  long evaluations = 0;       // energy evaluations in this solve (objective or gradient)
  double energy = 0;          // total objective at the solution
  double gnorm = 0;           // ||grad E|| at the solution
  double curvature_bound = std::numeric_limits<double>::quiet_NaN(); // lambda_min(H) > -bound (-relax_certify)
  long hook_changes = 0;      // iterations in which the iteration hook changed the objective
  bool interrupted = false;   // the hook stopped the solve (not converged, not failed)
  TaoConvergedReason reason = TAO_CONTINUE_ITERATING;
  double seconds = 0;
  bool converged() const { return reason > 0; }
  std::string reason_name() const;
};

class Relaxer {
public:
  Relaxer(Energy &energy, const RelaxSpec &spec) : energy_(energy), spec_(spec) {}
  Relaxer(const Relaxer &) = delete;
  Relaxer &operator=(const Relaxer &) = delete;
  ~Relaxer();
  // Creates the Tao (default type fire) and reads -tao_* options; creates the Hessian only
  // for solvers that use one.
  PetscErrorCode setup();
  // Minimises from the current positions of the energy; leaves the minimiser there.
  PetscErrorCode relax(RelaxStats *stats);
  Tao tao() const { return tao_; }
  // Runs at the start of every iteration of the following solves (with the energy's
  // positions at the iterate and the solver's iteration number), e.g. active shortening of
  // rest lengths or linker renewal. It reports whether it changed the objective, whether it is
  // done for this solve (it is then no longer called, which saves FIRE's re-evaluation after
  // each update) and whether the solve must stop here because the degrees of freedom are about
  // to change (a reconnection; RelaxStats::interrupted). No stopping rule is met in an
  // iteration whose hook changed the objective. Only FIRE (and TAO's bqnls/bncg) tolerate such
  // changes; an empty hook removes it.
  struct HookOutcome {
    bool changed = false, done = false, interrupt = false;
  };
  using IterationHook = std::function<PetscErrorCode(PetscInt iteration, HookOutcome *outcome)>;
  void set_iteration_hook(IterationHook hook) { hook_ = std::move(hook); }

  // Where a stage made of several solves stands (FIRE restarts after a reconnection): its
  // iterations so far and E_FB at its last energy check. A solve given the clock of the
  // interrupted one assesses the energy criterion every check_interval iterations of the
  // stage, against the stage's last check, as if the solve had not been interrupted;
  // without it a stage that restarts more often than check_interval would never be checked.
  struct StageClock {
    long iterations = 0;
    double checked_fiber_energy = std::numeric_limits<double>::quiet_NaN(); // NaN: no check yet
  };
  // For the next relax() only; any other relax() starts a stage of its own.
  void continue_stage(const StageClock &clock) { clock_ = clock; }
  // After relax(): the clock to hand to the solve that continues this stage.
  StageClock stage_clock() const { return finished_clock_; }

private:
  static PetscErrorCode convergence_test(Tao tao, void *ctx);
  static PetscErrorCode iteration_update(Tao tao, PetscInt its, void *ctx);
  PetscErrorCode stop_test(Tao tao, PetscInt its, bool *met);
  PetscErrorCode create_tao(const char *prefix, const char *default_type, Tao *tao);
  PetscErrorCode attach_hessian_if_used(Tao tao);
  PetscErrorCode certify(RelaxStats *stats);

  Energy &energy_;
  RelaxSpec spec_;
  Tao tao_ = nullptr, polish_ = nullptr;
  Vec x_ = nullptr, g_ = nullptr;
  Mat hessian_ = nullptr;
  ShiftedCholesky certificate_;
  // The running stage (its energy entry updated at every check) / the one after the last solve.
  StageClock clock_, finished_clock_;
  IterationHook hook_;
  bool hook_changed_ = false; // in the current iteration
  bool interrupted_ = false;
  long hook_changes_ = 0;
};

} // namespace sf
