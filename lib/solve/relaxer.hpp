#pragma once
// Relaxes an Energy with a TAO solver chosen at run time (-tao_type fire | nls | ntr | bnls
// | bqnls | lmvm | bncg ...), stopping by the paper's E_FB criterion or by gradient norms.
#include <petsctao.h>

#include <functional>
#include <limits>
#include <string>

#include "energy/energy.hpp"
#include "scene/scene_spec.hpp"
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
  double previous_fiber_energy_ = 0;
  IterationHook hook_;
  bool hook_changed_ = false; // in the current iteration
  bool interrupted_ = false;
  long hook_changes_ = 0;
};

} // namespace sf
