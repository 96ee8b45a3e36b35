// Shifted Newton (TAO type "snewton"): d = -(H + mu I)^{-1} g with a sparse Cholesky
// factorisation (CHOLMOD, solve/shifted_cholesky). A failed factorisation (H + mu I not
// positive definite) raises mu and refactors. Two globalisations:
//  - ratio (Levenberg–Marquardt): the step is accepted when the actual energy decrease is a
//    fair fraction rho of the quadratic model's; mu shrinks after good agreement, grows after
//    poor agreement or a rejection (a trust region in disguise);
//  - linesearch: mu is only what positive definiteness needs (shrinking after each success),
//    and a backtracking Armijo search scales the step.
// After an accepted step, chord steps reuse the factorisation while each cuts |g| by half:
// a factorisation costs seconds on the 32^3 network, a solve with it a few milliseconds.
#include "solve/shifted_newton.hpp"

#include "solve/shifted_cholesky.hpp"
#include "solve/tao_type_support.hpp"

namespace sf {
namespace {

constexpr const char *kType = "snewton";

enum class Globalization { Ratio, LineSearch };
const char *const kGlobalizations[] = {"ratio", "linesearch", "Globalization", "", nullptr};

struct TaoShiftedNewton {
  PetscReal shift_init, shift_min, shift_grow, shift_shrink; // mu schedule
  PetscReal max_step;       // largest node displacement per step
  PetscInt max_rejections;  // consecutive rejected trials before giving up
  PetscInt chord_steps;     // most solves with one factorisation after an accepted step
  Globalization globalization;
  ShiftedCholesky *cholesky; // of H + mu I
  Vec trial, trial_gradient, work;
  ShiftedNewtonStats stats;
};

// Largest per-node (3 entries) norm of d.
PetscErrorCode MaxNodeNorm(Vec d, PetscReal *max)
{
  const PetscScalar *a;
  PetscInt n;
  PetscReal local = 0.0;

  PetscFunctionBegin;
  PetscCall(VecGetLocalSize(d, &n));
  PetscCall(VecGetArrayRead(d, &a));
  for (PetscInt i = 0; i + 2 < n; i += 3) {
    const PetscReal s = PetscRealPart(a[i] * a[i] + a[i + 1] * a[i + 1] + a[i + 2] * a[i + 2]);
    local = PetscMax(local, s);
  }
  PetscCall(VecRestoreArrayRead(d, &a));
  local = PetscSqrtReal(local);
  PetscCallMPI(MPI_Allreduce(&local, max, 1, MPIU_REAL, MPIU_MAX, PetscObjectComm((PetscObject)d)));
  PetscFunctionReturn(0);
}

// Shifts the assembled Hessian to H + mu I (it holds H + *applied I) and factors it, raising
// mu until the factorisation succeeds. Past kMaxShift (a Hessian with huge negative curvature,
// e.g. next to a kink of the objective, or a rejection cascade) it gives up: *definite false.
constexpr PetscReal kMaxShift = 1e12;

PetscErrorCode FactorShifted(Tao tao, TaoShiftedNewton *sn, PetscReal *mu, PetscReal *applied, PetscBool *definite)
{
  PetscFunctionBegin;
  *definite = PETSC_FALSE;
  while (!*definite && *mu <= kMaxShift) {
    PetscCall(MatShift(tao->hessian, *mu - *applied));
    *applied = *mu;
    PetscCall(sn->cholesky->factor(tao->hessian, definite));
    if (!*definite) *mu *= sn->shift_grow;
  }
  if (!*definite) {
    sn->stats.shift_exhausted = PETSC_TRUE;
    PetscCall(PetscInfo(tao, "snewton: H + mu I is not positive definite even for mu = %g\n", (double)*mu));
  }
  PetscFunctionReturn(0);
}

// Evaluates f and g at the trial point.
PetscErrorCode EvaluateTrial(Tao tao, TaoShiftedNewton *sn, PetscReal *f, PetscReal *gnorm)
{
  PetscFunctionBegin;
  PetscCall(TaoComputeObjectiveAndGradient(tao, sn->trial, f, sn->trial_gradient));
  PetscCall(VecNorm(sn->trial_gradient, NORM_2, gnorm));
  PetscFunctionReturn(0);
}

// Whether an energy decrease this small is lost in the rounding of f: acceptance then goes by
// the gradient norm instead (else a solve near gatol 1e-8 rejects every step for ever).
bool BelowRounding(PetscReal decrease, PetscReal f) { return PetscAbsReal(decrease) < 1e3 * PETSC_MACHINE_EPSILON * PetscMax(PetscAbsReal(f), 1.0); }

PetscErrorCode Accept(Tao tao, TaoShiftedNewton *sn, PetscReal f_new, PetscReal g_new, PetscReal *f, PetscReal *gnorm)
{
  PetscFunctionBegin;
  PetscCall(VecCopy(sn->trial, tao->solution));
  PetscCall(VecCopy(sn->trial_gradient, tao->gradient));
  *f = f_new;
  *gnorm = g_new;
  PetscFunctionReturn(0);
}

// The Newton direction d = -(H + mu I)^{-1} g, capped to max_step per node; returns the cap
// factor applied.
PetscErrorCode Direction(Tao tao, TaoShiftedNewton *sn, PetscReal *scale)
{
  PetscReal largest;

  PetscFunctionBegin;
  PetscCall(sn->cholesky->solve(tao->gradient, tao->stepdirection));
  PetscCall(VecScale(tao->stepdirection, -1.0));
  PetscCall(MaxNodeNorm(tao->stepdirection, &largest));
  *scale = largest > sn->max_step ? sn->max_step / largest : 1.0;
  if (*scale < 1.0) PetscCall(VecScale(tao->stepdirection, *scale));
  PetscFunctionReturn(0);
}

// Quadratic model decrease -(g.d + d.H d / 2) of the unshifted H (the matrix holds H + mu I).
PetscErrorCode PredictedDecrease(Tao tao, TaoShiftedNewton *sn, PetscReal mu, PetscReal *pred)
{
  PetscScalar gd, dHd, dd;

  PetscFunctionBegin;
  PetscCall(MatMult(tao->hessian, tao->stepdirection, sn->work));
  PetscCall(VecDot(tao->gradient, tao->stepdirection, &gd));
  PetscCall(VecDot(sn->work, tao->stepdirection, &dHd));
  PetscCall(VecDot(tao->stepdirection, tao->stepdirection, &dd));
  *pred = -PetscRealPart(gd) - 0.5 * (PetscRealPart(dHd) - mu * PetscRealPart(dd));
  PetscFunctionReturn(0);
}

// One ratio-controlled iteration: factor, step, compare with the model; on rejection raise mu
// and retry. Returns whether a step was accepted (false: too many rejections).
PetscErrorCode RatioIteration(Tao tao, TaoShiftedNewton *sn, PetscReal *mu, PetscReal *grow, PetscReal *f, PetscReal *gnorm, PetscBool *accepted)
{
  PetscReal applied = 0.0;

  PetscFunctionBegin;
  *accepted = PETSC_FALSE;
  for (PetscInt r = 0; r <= sn->max_rejections && !*accepted; ++r) {
    PetscReal scale, pred = 0, f_new, g_new;
    PetscBool definite;
    PetscCall(FactorShifted(tao, sn, mu, &applied, &definite));
    if (!definite) break;
    PetscCall(Direction(tao, sn, &scale));
    PetscCall(PredictedDecrease(tao, sn, *mu, &pred));
    PetscCall(VecWAXPY(sn->trial, 1.0, tao->stepdirection, tao->solution));
    PetscCall(EvaluateTrial(tao, sn, &f_new, &g_new));
    const PetscReal rho = pred > 0 ? (*f - f_new) / pred : -1.0;
    PetscCall(PetscInfo(tao, "snewton: mu %g, step scale %g, predicted %g, actual %g, rho %g\n", (double)*mu, (double)scale, (double)pred, (double)(*f - f_new), (double)rho));
    const bool rounding = BelowRounding(pred, *f);
    if (rounding ? g_new < *gnorm : rho > 1e-4 && f_new <= *f) {
      PetscCall(Accept(tao, sn, f_new, g_new, f, gnorm));
      *accepted = PETSC_TRUE;
      // Nielsen's update: shrink smoothly with the model's agreement, never below shift_shrink.
      const PetscReal agreement = rounding ? 1.0 : PetscMin(rho, 1.0);
      const PetscReal c = 2.0 * agreement - 1.0;
      *mu = PetscMax(*mu * PetscMax(sn->shift_shrink, 1.0 - c * c * c), sn->shift_min);
      *grow = sn->shift_grow;
    } else {
      ++sn->stats.rejected_steps;
      *mu *= *grow;
      *grow *= 2.0; // consecutive rejections raise mu ever faster
    }
  }
  PetscFunctionReturn(0);
}

// One line-search iteration: the smallest working shift from the schedule, then backtracking
// on the Armijo condition (halving, at most 30 times) before raising mu.
PetscErrorCode LineSearchIteration(Tao tao, TaoShiftedNewton *sn, PetscReal *mu, PetscReal *f, PetscReal *gnorm, PetscBool *accepted)
{
  PetscReal applied = 0.0;

  PetscFunctionBegin;
  *accepted = PETSC_FALSE;
  for (PetscInt r = 0; r <= sn->max_rejections && !*accepted; ++r) {
    PetscReal scale, f_new, g_new;
    PetscScalar gd;
    PetscBool definite;
    PetscCall(FactorShifted(tao, sn, mu, &applied, &definite));
    if (!definite) break;
    PetscCall(Direction(tao, sn, &scale));
    PetscCall(VecDot(tao->gradient, tao->stepdirection, &gd));
    for (PetscReal alpha = 1.0; alpha > 1e-9 && !*accepted; alpha *= 0.5) {
      PetscCall(VecWAXPY(sn->trial, alpha, tao->stepdirection, tao->solution));
      PetscCall(EvaluateTrial(tao, sn, &f_new, &g_new));
      const bool rounding = BelowRounding(alpha * PetscRealPart(gd), *f);
      if (rounding ? g_new < *gnorm : f_new <= *f + 1e-4 * alpha * PetscRealPart(gd)) {
        PetscCall(Accept(tao, sn, f_new, g_new, f, gnorm));
        *accepted = PETSC_TRUE;
      } else ++sn->stats.rejected_steps;
    }
    if (*accepted) *mu = PetscMax(*mu * sn->shift_shrink, sn->shift_min);
    else *mu *= sn->shift_grow;
  }
  PetscFunctionReturn(0);
}

// Chord steps with the factorisation just used, while each at least halves |g| and lowers f.
PetscErrorCode ChordSteps(Tao tao, TaoShiftedNewton *sn, PetscReal *f, PetscReal *gnorm)
{
  PetscFunctionBegin;
  for (PetscInt taken = 0; taken < sn->chord_steps && tao->reason == TAO_CONTINUE_ITERATING; ++taken) {
    PetscReal scale, f_new, g_new;
    PetscCall(Direction(tao, sn, &scale));
    PetscCall(VecWAXPY(sn->trial, 1.0, tao->stepdirection, tao->solution));
    PetscCall(EvaluateTrial(tao, sn, &f_new, &g_new));
    if (!((f_new <= *f || BelowRounding(*f - f_new, *f)) && g_new <= 0.5 * *gnorm)) break;
    PetscCall(Accept(tao, sn, f_new, g_new, f, gnorm));
    ++tao->niter;
    PetscCall(ReportIterate(tao, *f, *gnorm, 1.0));
  }
  PetscFunctionReturn(0);
}

PetscErrorCode TaoSolve_ShiftedNewton(Tao tao)
{
  auto *sn = static_cast<TaoShiftedNewton *>(tao->data);
  PetscReal f, gnorm, mu = sn->shift_init, grow = sn->shift_grow;

  PetscFunctionBegin;
  sn->stats = ShiftedNewtonStats{};
  sn->cholesky->reset_counts();
  tao->reason = TAO_CONTINUE_ITERATING;
  PetscCall(TaoComputeObjectiveAndGradient(tao, tao->solution, &f, tao->gradient));
  PetscCall(VecNorm(tao->gradient, NORM_2, &gnorm));
  PetscCall(ReportIterate(tao, f, gnorm, 0.0));

  while (tao->reason == TAO_CONTINUE_ITERATING) {
    if (tao->ops->update) {
      PetscCall((*tao->ops->update)(tao, tao->niter, tao->user_update));
      if (tao->reason != TAO_CONTINUE_ITERATING) break;
      PetscCall(TaoComputeObjectiveAndGradient(tao, tao->solution, &f, tao->gradient));
      PetscCall(VecNorm(tao->gradient, NORM_2, &gnorm));
    }
    PetscCall(TaoComputeHessian(tao, tao->solution, tao->hessian, tao->hessian_pre));
    PetscBool accepted;
    if (sn->globalization == Globalization::Ratio) PetscCall(RatioIteration(tao, sn, &mu, &grow, &f, &gnorm, &accepted));
    else PetscCall(LineSearchIteration(tao, sn, &mu, &f, &gnorm, &accepted));
    if (!accepted) { // no shift makes H + mu I definite, or every trial step was rejected
      if (!sn->stats.shift_exhausted) PetscCall(PetscInfo(tao, "snewton: %" PetscInt_FMT " consecutive rejected steps\n", sn->max_rejections + 1));
      tao->reason = TAO_DIVERGED_LS_FAILURE;
      break;
    }
    ++tao->niter;
    PetscCall(ReportIterate(tao, f, gnorm, 1.0));
    PetscCall(ChordSteps(tao, sn, &f, &gnorm));
  }
  sn->stats.final_shift = mu;
  sn->stats.factorizations = sn->cholesky->attempts();
  sn->stats.indefinite = sn->cholesky->failures();
  PetscFunctionReturn(0);
}

PetscErrorCode TaoSetUp_ShiftedNewton(Tao tao)
{
  auto *sn = static_cast<TaoShiftedNewton *>(tao->data);

  PetscFunctionBegin;
  PetscCheck(tao->hessian, PetscObjectComm((PetscObject)tao), PETSC_ERR_ORDER, "snewton needs a Hessian (TaoSetHessian)");
  if (!tao->gradient) PetscCall(VecDuplicate(tao->solution, &tao->gradient));
  if (!tao->stepdirection) PetscCall(VecDuplicate(tao->solution, &tao->stepdirection));
  if (!sn->trial) PetscCall(VecDuplicate(tao->solution, &sn->trial));
  if (!sn->trial_gradient) PetscCall(VecDuplicate(tao->solution, &sn->trial_gradient));
  if (!sn->work) PetscCall(VecDuplicate(tao->solution, &sn->work));
  PetscFunctionReturn(0);
}

PetscErrorCode TaoDestroy_ShiftedNewton(Tao tao)
{
  auto *sn = static_cast<TaoShiftedNewton *>(tao->data);

  PetscFunctionBegin;
  delete sn->cholesky;
  PetscCall(VecDestroy(&sn->trial));
  PetscCall(VecDestroy(&sn->trial_gradient));
  PetscCall(VecDestroy(&sn->work));
  PetscCall(PetscFree(tao->data));
  PetscFunctionReturn(0);
}

PetscErrorCode TaoSetFromOptions_ShiftedNewton(Tao tao, PetscOptionItems *PetscOptionsObject)
{
  auto *sn = static_cast<TaoShiftedNewton *>(tao->data);
  MPI_Comm comm = PetscObjectComm((PetscObject)tao);
  PetscInt glob = static_cast<PetscInt>(sn->globalization);

  PetscFunctionBegin;
  PetscOptionsHeadBegin(PetscOptionsObject, "Shifted Newton (H + mu I, CHOLMOD) for unconstrained optimization");
  PetscCall(PetscOptionsEList("-tao_snewton_globalization", "Step control", "", kGlobalizations, 2, kGlobalizations[glob], &glob, nullptr));
  PetscCall(PetscOptionsReal("-tao_snewton_shift_init", "Initial shift mu", "", sn->shift_init, &sn->shift_init, nullptr));
  PetscCall(PetscOptionsReal("-tao_snewton_shift_min", "Smallest shift", "", sn->shift_min, &sn->shift_min, nullptr));
  PetscCall(PetscOptionsReal("-tao_snewton_shift_grow", "Shift factor after a failed factorisation or a rejected step", "", sn->shift_grow, &sn->shift_grow, nullptr));
  PetscCall(PetscOptionsReal("-tao_snewton_shift_shrink", "Shift factor after a good step", "", sn->shift_shrink, &sn->shift_shrink, nullptr));
  PetscCall(PetscOptionsReal("-tao_snewton_max_step", "Largest node displacement per step", "", sn->max_step, &sn->max_step, nullptr));
  PetscCall(PetscOptionsInt("-tao_snewton_max_rejections", "Consecutive rejected steps before giving up", "", sn->max_rejections, &sn->max_rejections, nullptr));
  PetscCall(PetscOptionsInt("-tao_snewton_chord_steps", "Most extra steps with one factorisation", "", sn->chord_steps, &sn->chord_steps, nullptr));
  PetscOptionsHeadEnd();
  sn->globalization = static_cast<Globalization>(glob);
  PetscCheck(sn->shift_min > 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-tao_snewton_shift_min must be > 0, got %g", (double)sn->shift_min);
  PetscCheck(sn->shift_init >= sn->shift_min, comm, PETSC_ERR_ARG_OUTOFRANGE, "-tao_snewton_shift_init must be >= -tao_snewton_shift_min, got %g", (double)sn->shift_init);
  PetscCheck(sn->shift_grow > 1, comm, PETSC_ERR_ARG_OUTOFRANGE, "-tao_snewton_shift_grow must be > 1, got %g", (double)sn->shift_grow);
  PetscCheck(sn->shift_shrink > 0 && sn->shift_shrink < 1, comm, PETSC_ERR_ARG_OUTOFRANGE, "-tao_snewton_shift_shrink must be in (0, 1), got %g", (double)sn->shift_shrink);
  PetscCheck(sn->max_step > 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-tao_snewton_max_step must be > 0, got %g", (double)sn->max_step);
  PetscCheck(sn->max_rejections >= 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-tao_snewton_max_rejections must be >= 0, got %" PetscInt_FMT, sn->max_rejections);
  PetscCheck(sn->chord_steps >= 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-tao_snewton_chord_steps must be >= 0, got %" PetscInt_FMT, sn->chord_steps);
  PetscFunctionReturn(0);
}

PetscErrorCode TaoView_ShiftedNewton(Tao tao, PetscViewer viewer)
{
  const auto *sn = static_cast<const TaoShiftedNewton *>(tao->data);
  PetscBool isascii;

  PetscFunctionBegin;
  PetscCall(PetscObjectTypeCompare((PetscObject)viewer, PETSCVIEWERASCII, &isascii));
  if (!isascii) PetscFunctionReturn(0);
  PetscCall(PetscViewerASCIIPushTab(viewer));
  PetscCall(PetscViewerASCIIPrintf(viewer, "Shifted Newton (%s): shift init %g, min %g, grow %g, shrink %g, max_step %g, chord steps %" PetscInt_FMT "\n", kGlobalizations[static_cast<int>(sn->globalization)], (double)sn->shift_init, (double)sn->shift_min, (double)sn->shift_grow, (double)sn->shift_shrink, (double)sn->max_step, sn->chord_steps));
  PetscCall(PetscViewerASCIIPrintf(viewer, "Last solve: %" PetscInt_FMT " factorisations (%" PetscInt_FMT " indefinite), %" PetscInt_FMT " rejected trials, final shift %g\n", sn->stats.factorizations, sn->stats.indefinite, sn->stats.rejected_steps, (double)sn->stats.final_shift));
  PetscCall(PetscViewerASCIIPopTab(viewer));
  PetscFunctionReturn(0);
}

PetscErrorCode TaoCreate_ShiftedNewton(Tao tao)
{
  TaoShiftedNewton *sn;

  PetscFunctionBegin;
  PetscCall(PetscNew(&sn));
  sn->cholesky       = new ShiftedCholesky;
  sn->shift_init     = 1e-3;
  sn->shift_min      = 1e-10;
  sn->shift_grow     = 2.0;
  sn->shift_shrink   = 1.0 / 3.0;
  sn->max_step       = 0.5;
  sn->max_rejections = 40;
  sn->chord_steps    = 0;
  sn->globalization  = Globalization::Ratio;
  tao->data          = sn;

  tao->ops->setup          = TaoSetUp_ShiftedNewton;
  tao->ops->solve          = TaoSolve_ShiftedNewton;
  tao->ops->setfromoptions = TaoSetFromOptions_ShiftedNewton;
  tao->ops->view           = TaoView_ShiftedNewton;
  tao->ops->destroy        = TaoDestroy_ShiftedNewton;

  SetGradientSolverDefaults(tao, 500);
  PetscFunctionReturn(0);
}

} // namespace

PetscErrorCode RegisterShiftedNewtonTao()
{
  PetscFunctionBegin;
  PetscCall(TaoRegister(kType, TaoCreate_ShiftedNewton));
  PetscFunctionReturn(0);
}

PetscErrorCode TaoShiftedNewtonGetStats(Tao tao, ShiftedNewtonStats *stats)
{
  PetscBool is;

  PetscFunctionBegin;
  PetscCall(PetscObjectTypeCompare((PetscObject)tao, kType, &is));
  PetscCheck(is, PetscObjectComm((PetscObject)tao), PETSC_ERR_ARG_WRONG, "TaoShiftedNewtonGetStats() needs a Tao of type snewton");
  *stats = static_cast<const TaoShiftedNewton *>(tao->data)->stats;
  PetscFunctionReturn(0);
}

} // namespace sf
