#include "solve/relaxer.hpp"

#include <cmath>

#include "solve/fire.hpp"
#include "solve/solver_types.hpp"

namespace sf {

std::string RelaxStats::reason_name() const { return TaoConvergedReasons[reason]; }

Relaxer::~Relaxer()
{
  // Destructors cannot propagate PETSc errors; destruction of valid objects does not fail.
  (void)TaoDestroy(&tao_);
  (void)TaoDestroy(&polish_);
  (void)MatDestroy(&hessian_);
  (void)VecDestroy(&x_);
  (void)VecDestroy(&g_);
}

PetscErrorCode Relaxer::create_tao(const char *prefix, const char *default_type, Tao *tao)
{
  PetscFunctionBeginUser;
  PetscCall(TaoCreate(PETSC_COMM_SELF, tao));
  PetscCall(TaoSetOptionsPrefix(*tao, prefix));
  PetscCall(TaoSetType(*tao, default_type));
  PetscCall(TaoSetSolution(*tao, x_));
  PetscCall(TaoSetObjective(*tao, TaoEnergyObjective, &energy_));
  PetscCall(TaoSetObjectiveAndGradient(*tao, nullptr, TaoEnergyObjectiveGradient, &energy_));
  PetscCall(TaoSetMaximumIterations(*tao, 1000000));
  PetscCall(TaoSetMaximumFunctionEvaluations(*tao, -1));
  PetscFunctionReturn(0);
}

PetscErrorCode Relaxer::attach_hessian_if_used(Tao tao)
{
  PetscBool second_order;
  PetscFunctionBeginUser;
  PetscCall(PetscObjectTypeCompareAny((PetscObject)tao, &second_order, TAONLS, TAONTR, TAONTL, TAOBNLS, TAOBNTR, TAOBNTL,
                                      TAOTRON, "snewton", ""));
  if (!second_order) PetscFunctionReturn(0);
  if (!hessian_) {
    energy_.set_hessian_shift(spec_.hessian_shift);
    PetscCall(energy_.create_hessian(&hessian_));
  }
  PetscCall(TaoSetHessian(tao, hessian_, hessian_, TaoEnergyHessian, &energy_));
  PetscFunctionReturn(0);
}

PetscErrorCode Relaxer::setup()
{
  PetscFunctionBeginUser;
  PetscCall(RegisterSolverTypes());
  PetscCall(energy_.create_vector(&x_));
  PetscCall(VecDuplicate(x_, &g_));
  PetscCall(create_tao(nullptr, "fire", &tao_));
  PetscCall(TaoFireSetLocalPower(tao_, spec_.fire_local_power ? PETSC_TRUE : PETSC_FALSE)); // the default; -tao_fire_local_power overrides
  // Defaults before options: the energy and force criteria impose no TAO tolerance (the
  // paper's rules are tested in convergence_test); the gradient criterion uses an absolute one only (TAO's relative grtol would
  // stop early on a badly scaled start). Iteration caps end hopeless solves with a reason.
  if (spec_.criterion == Criterion::Gradient) PetscCall(TaoSetTolerances(tao_, 1e-8, 0.0, 0.0));
  else PetscCall(TaoSetTolerances(tao_, 0.0, 0.0, 0.0));
  PetscCall(TaoSetConvergenceTest(tao_, convergence_test, this));
  PetscCall(TaoSetFromOptions(tao_));
  PetscCall(attach_hessian_if_used(tao_));
  if (spec_.polish) {
    // Second stage from the first stage's result, options prefixed -polish_ (e.g.
    // -polish_tao_type nls): a Newton polish of a state that a first-order method brought
    // near a minimum, where the Hessian is (nearly) positive semi-definite.
    PetscCall(create_tao("polish_", TAONLS, &polish_));
    PetscCall(TaoSetTolerances(polish_, 1e-8, 0.0, 0.0));
    PetscCall(TaoSetFromOptions(polish_));
    PetscCall(attach_hessian_if_used(polish_));
  }
  PetscFunctionReturn(0);
}

// Whether the scene's own stopping rule holds at iteration its. Energy (paper), assessed
// every check_interval iterations: |dE_FB| < atol or |dE_FB|/|E_FB_prev| < rtol, with
// E_FB_prev the value at the previous check. Force (toy control): ||grad E||^2 over the free
// DOFs, which is the sum of squared forces, below force_sq_atol.
PetscErrorCode Relaxer::stop_test(Tao tao, PetscInt its, bool *met)
{
  PetscFunctionBeginUser;
  *met = false;
  if (spec_.criterion == Criterion::Energy && its > 0 && (clock_.iterations + its) % spec_.check_interval == 0) {
    Vec x;
    PetscCall(TaoGetSolution(tao, &x));
    PetscCall(energy_.scatter(x));
    const double e = energy_.group_energy(TermGroup::Fiber);
    const double change = std::fabs(e - clock_.checked_fiber_energy);
    const double prev = std::fabs(clock_.checked_fiber_energy);
    clock_.checked_fiber_energy = e;
    *met = change < spec_.energy_atol || (prev > 0 && change / prev < spec_.energy_rtol);
  }
  if (spec_.criterion == Criterion::Force) {
    PetscReal f, gnorm;
    PetscCall(TaoGetSolutionStatus(tao, nullptr, &f, &gnorm, nullptr, nullptr, nullptr));
    *met = gnorm * gnorm < spec_.force_sq_atol;
  }
  PetscFunctionReturn(0);
}

PetscErrorCode Relaxer::convergence_test(Tao tao, void *ctx)
{
  auto *self = static_cast<Relaxer *>(ctx);
  TaoConvergedReason reason;
  PetscInt its;
  PetscFunctionBeginUser;
  PetscCall(TaoDefaultConvergenceTest(tao, nullptr));
  PetscCall(TaoGetConvergedReason(tao, &reason));
  PetscCall(TaoGetIterationNumber(tao, &its));
  // A tolerance met too early, or while the hook is still changing the objective, does not
  // count; failures and caps (reason < 0) stand.
  const bool may_stop = self->clock_.iterations + its >= self->spec_.min_iterations && !self->hook_changed_;
  self->hook_changed_ = false; // consumed: the next iteration's hook (if any) sets it again
  if (reason > 0 && !may_stop) {
    PetscCall(TaoSetConvergedReason(tao, TAO_CONTINUE_ITERATING));
    reason = TAO_CONTINUE_ITERATING;
  }
  if (reason != TAO_CONTINUE_ITERATING) PetscFunctionReturn(0);
  bool met;
  PetscCall(self->stop_test(tao, its, &met));
  if (met && may_stop) PetscCall(TaoSetConvergedReason(tao, TAO_CONVERGED_USER));
  PetscFunctionReturn(0);
}

PetscErrorCode Relaxer::iteration_update(Tao tao, PetscInt its, void *ctx)
{
  auto *self = static_cast<Relaxer *>(ctx);
  Vec x;
  HookOutcome outcome;
  PetscFunctionBeginUser;
  PetscCall(TaoGetSolution(tao, &x));
  PetscCall(self->energy_.scatter(x));
  PetscCall(self->hook_(its, &outcome));
  self->hook_changed_ = outcome.changed;
  if (outcome.changed) ++self->hook_changes_;
  else PetscCall(TaoFireSetObjectiveUnchanged(tao));
  if (outcome.done) PetscCall(TaoSetUpdate(tao, nullptr, nullptr));
  if (outcome.interrupt) {
    self->interrupted_ = true;
    PetscCall(TaoSetConvergedReason(tao, TAO_CONVERGED_USER));
  }
  PetscFunctionReturn(0);
}

PetscErrorCode Relaxer::relax(RelaxStats *stats)
{
  PetscLogDouble t0, t1;
  PetscFunctionBeginUser;
  PetscCall(PetscTime(&t0));
  const long evals0 = energy_.evaluations();
  if (std::isnan(clock_.checked_fiber_energy)) clock_.checked_fiber_energy = energy_.group_energy(TermGroup::Fiber); // a new stage
  PetscCall(energy_.gather(x_));
  hook_changed_ = static_cast<bool>(hook_); // a hook not yet run may still change the objective
  hook_changes_ = 0;
  interrupted_ = false;
  PetscCall(TaoSetUpdate(tao_, hook_ ? iteration_update : nullptr, this));
  PetscCall(TaoSolve(tao_));
  stats->hook_changes = hook_changes_;
  stats->interrupted = interrupted_;
  PetscCall(TaoGetConvergedReason(tao_, &stats->reason));
  PetscCall(TaoGetIterationNumber(tao_, &stats->iterations));
  finished_clock_ = {clock_.iterations + stats->iterations, clock_.checked_fiber_energy};
  clock_ = {};
  if (polish_ && !interrupted_) {
    PetscInt its;
    PetscCall(TaoSolve(polish_));
    PetscCall(TaoGetConvergedReason(polish_, &stats->reason));
    PetscCall(TaoGetIterationNumber(polish_, &its));
    stats->polish_iterations = its;
  }
  PetscCall(energy_.scatter(x_)); // the last evaluation may have been a rejected trial point
  PetscCall(PetscTime(&t1));
  PetscReal f;
  PetscCall(energy_.objective_gradient(x_, &f, g_));
  PetscCall(VecNorm(g_, NORM_2, &stats->gnorm));
  // Every entry can be finite while the state has overflowed (|g| = inf): that realisation has
  // failed, it is not an unconverged step.
  if (!std::isfinite(stats->gnorm) || stats->reason == TAO_DIVERGED_NAN) {
    PetscReal gmax;
    PetscCall(VecNorm(g_, NORM_INFINITY, &gmax));
    SETERRQ(PETSC_COMM_SELF, PETSC_ERR_FP, "non-finite gradient norm during %s (energy %g, largest gradient entry %g, solver reason %s)",
            energy_.context().c_str(), static_cast<double>(f), static_cast<double>(gmax), TaoConvergedReasons[stats->reason]);
  }
  stats->energy = f;
  stats->evaluations = energy_.evaluations() - evals0;
  stats->seconds = t1 - t0;
  if (spec_.certify) PetscCall(certify(stats));
  PetscFunctionReturn(0);
}

// The Hessian at the solution, shifted by the smallest eps in 1e-10, 1e-9, ..., 1 that makes it
// positive definite: lambda_min(H) > -eps. Not part of the solve's wall time.
PetscErrorCode Relaxer::certify(RelaxStats *stats)
{
  PetscReal bound;
  PetscFunctionBeginUser;
  if (!hessian_) PetscCall(energy_.create_hessian(&hessian_));
  energy_.set_hessian_shift(0); // the bound is for the energy's own Hessian
  PetscCall(energy_.hessian(x_, hessian_));
  energy_.set_hessian_shift(spec_.hessian_shift);
  PetscCall(CurvatureBound(certificate_, hessian_, 1e-10, &bound));
  stats->curvature_bound = bound;
  PetscFunctionReturn(0);
}

} // namespace sf
