// FIRE 2.0 (Guénolé et al., Comput. Mater. Sci. 175, 109584, 2020) as TAO type "fire":
// damped molecular dynamics with unit masses, force F = -grad f, semi-implicit Euler.
// The solve loop follows PETSc's own unconstrained solvers (history, monitor, convergence
// test and update hook once per iteration); the private TAO struct pins PETSc 3.18.
#include "solve/fire.hpp"

#include <type_traits>

#include "solve/fire_passes.hpp"
#include "solve/tao_type_support.hpp"

namespace sf {
namespace {

constexpr const char *kFireType = "fire";

struct TaoFire {
  PetscReal dt_max, dt_start, dt_min;     // time-step bounds and initial step
  PetscReal f_inc, f_dec;                 // time-step growth / shrink factors
  PetscReal alpha_start, f_alpha;         // velocity-mixing coefficient and its decay
  PetscReal max_step;                     // largest displacement of one node per iteration
  PetscInt n_delay, n_neg_max;            // steps before dt may grow; uphill steps allowed
  PetscBool initial_delay;                // no dt decrease during the first n_delay steps
  PetscBool local_power;                  // power test per node (see TaoSolve_FIRE)
  PetscBool dt_start_set, dt_min_set;     // given explicitly; else derived from dt_max
  PetscBool objective_unchanged;          // set by the update hook of this iteration
  Vec v;                                  // velocity
  FireStats stats;                        // of the last solve
};

// Entries per node for the displacement limit: 3 if every rank owns whole triples, else 1.
PetscErrorCode NodeBlock(Vec x, PetscInt *block)
{
  PetscInt n;
  PetscBool triples;

  PetscFunctionBegin;
  PetscCall(VecGetLocalSize(x, &n));
  triples = (PetscBool)(n % 3 == 0);
  PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, &triples, 1, MPIU_BOOL, MPI_LAND, PetscObjectComm((PetscObject)x)));
  *block = triples ? 3 : 1;
  PetscFunctionReturn(0);
}

static_assert(std::is_same_v<PetscScalar, double>, "the FIRE passes work on real double vectors");

// The state FIRE needs after an evaluation at the current solution.
struct Evaluated {
  PetscReal f, gnorm, gv;     // objective, |grad f|, grad f . v
  PetscReal uphill, nodes;    // nodes with F_i . v_i < 0 (the per-node power test), of how many
};

// Evaluates at the current solution, with the sums over g and v in one pass (solve/fire_passes);
// an Inf/NaN in f or the gradient stops with TAO_DIVERGED_NAN.
PetscErrorCode Evaluate(Tao tao, Vec v, PetscInt block, Evaluated *e)
{
  const PetscScalar *ga, *va;
  PetscInt n;

  PetscFunctionBegin;
  PetscCall(TaoComputeObjectiveAndGradient(tao, tao->solution, &e->f, tao->gradient));
  PetscCall(VecGetLocalSize(v, &n));
  PetscCall(VecGetArrayRead(tao->gradient, &ga));
  PetscCall(VecGetArrayRead(v, &va));
  const GradientSums sums = gradient_sums(ga, va, static_cast<std::size_t>(n), static_cast<int>(block));
  PetscCall(VecRestoreArrayRead(v, &va));
  PetscCall(VecRestoreArrayRead(tao->gradient, &ga));
  PetscReal total[4] = {sums.gv, sums.gg, static_cast<PetscReal>(sums.uphill), static_cast<PetscReal>(n / block)};
  PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, total, 4, MPIU_REAL, MPIU_SUM, PetscObjectComm((PetscObject)v)));
  e->gv     = total[0];
  e->gnorm  = PetscSqrtReal(total[1]);
  e->uphill = total[2];
  e->nodes  = total[3];
  if (PetscIsInfOrNanReal(e->f) || PetscIsInfOrNanReal(e->gnorm)) {
    PetscCall(PetscInfo(tao, "FIRE: objective or gradient is Inf or NaN\n"));
    tao->reason = TAO_DIVERGED_NAN;
  }
  PetscFunctionReturn(0);
}

// The velocity update (velocity_pass); returns |v|.
PetscErrorCode VelocityPass(Vec g, Vec v, Vec dx, PetscReal dt, PetscBool uphill, PetscBool local, PetscInt block, PetscReal *vnorm, PetscInt *restarted)
{
  const PetscScalar *ga;
  PetscScalar *va, *da;
  PetscInt n;

  PetscFunctionBegin;
  PetscCall(VecGetLocalSize(v, &n));
  PetscCall(VecGetArrayRead(g, &ga));
  PetscCall(VecGetArray(v, &va));
  PetscCall(VecGetArrayWrite(dx, &da));
  std::size_t restarted_here = 0;
  const PetscReal sum = velocity_pass(ga, va, da, static_cast<std::size_t>(n), static_cast<int>(block), dt, uphill, local, &restarted_here);
  *restarted += static_cast<PetscInt>(restarted_here);
  PetscCall(VecRestoreArrayWrite(dx, &da));
  PetscCall(VecRestoreArray(v, &va));
  PetscCall(VecRestoreArrayRead(g, &ga));
  PetscCallMPI(MPI_Allreduce(&sum, vnorm, 1, MPIU_REAL, MPIU_SUM, PetscObjectComm((PetscObject)v)));
  *vnorm = PetscSqrtReal(*vnorm);
  PetscFunctionReturn(0);
}

// The mixing and the step (mixing_pass); returns the largest per-node norm of dx.
PetscErrorCode MixingPass(Vec g, Vec v, Vec dx, PetscReal dt, PetscReal alpha, PetscReal mix, PetscInt block, PetscReal *max)
{
  const PetscScalar *ga;
  PetscScalar *va, *da;
  PetscInt n;

  PetscFunctionBegin;
  PetscCall(VecGetLocalSize(v, &n));
  PetscCall(VecGetArrayRead(g, &ga));
  PetscCall(VecGetArray(v, &va));
  PetscCall(VecGetArray(dx, &da));
  const PetscReal largest = PetscSqrtReal(mixing_pass(ga, va, da, static_cast<std::size_t>(n), static_cast<int>(block), dt, alpha, mix));
  PetscCall(VecRestoreArray(dx, &da));
  PetscCall(VecRestoreArray(v, &va));
  PetscCall(VecRestoreArrayRead(g, &ga));
  PetscCallMPI(MPI_Allreduce(&largest, max, 1, MPIU_REAL, MPIU_MAX, PetscObjectComm((PetscObject)v)));
  PetscFunctionReturn(0);
}

PetscErrorCode TaoSolve_FIRE(Tao tao)
{
  TaoFire *fire = static_cast<TaoFire *>(tao->data);
  Vec x = tao->solution, g = tao->gradient, dx = tao->stepdirection, v = fire->v;
  Evaluated e;
  PetscReal dt = fire->dt_start, alpha = fire->alpha_start;
  PetscInt npos = 0, nneg = 0, block = 3;

  PetscFunctionBegin;
  if (tao->XL || tao->XU || tao->ops->computebounds) PetscCall(PetscInfo(tao, "WARNING: variable bounds are ignored by FIRE\n"));
  fire->stats = FireStats{0, 0, 0, dt};
  PetscCall(NodeBlock(x, &block));
  PetscCall(VecZeroEntries(v));

  tao->reason = TAO_CONTINUE_ITERATING;
  PetscCall(Evaluate(tao, v, block, &e));
  if (tao->reason == TAO_CONTINUE_ITERATING) PetscCall(ReportIterate(tao, e.f, e.gnorm, 0.0));

  while (tao->reason == TAO_CONTINUE_ITERATING) {
    // The hook may change the objective (or stop the solve): re-evaluate so F matches it.
    if (tao->ops->update) {
      fire->objective_unchanged = PETSC_FALSE;
      PetscCall((*tao->ops->update)(tao, tao->niter, tao->user_update));
      if (!fire->objective_unchanged) PetscCall(Evaluate(tao, v, block, &e));
      if (tao->reason != TAO_CONTINUE_ITERATING) break;
    }

    // Power test P = F.v = -g.v; skipped on the first iteration, where v = 0.
    PetscBool uphill = PETSC_FALSE;
    if (tao->niter > 0) {
      // The per-node test (-tao_fire_local_power): at a kink of the objective (a cell edge
      // collapsed to a point) the few nodes at the kink overshoot at every step and their uphill
      // power outweighs the rest, so the global test would restart every step and FIRE stall far
      // from the minimum. Per node, only those nodes restart (VelocityPass); the whole system
      // restarts when most nodes move uphill (a time step too large).
      const PetscBool downhill = (PetscBool)(fire->local_power ? e.uphill <= 0.5 * e.nodes : -e.gv > 0.0);
      if (downhill) { // accelerate after n_delay steps
        ++npos;
        nneg = 0;
        if (npos > fire->n_delay) {
          dt = PetscMin(dt * fire->f_inc, fire->dt_max);
          alpha *= fire->f_alpha;
        }
      } else { // uphill: slow down, undo half of the last step, stop
        npos = 0;
        if (++nneg > fire->n_neg_max) {
          PetscCall(PetscInfo(tao, "FIRE: more than %" PetscInt_FMT " consecutive uphill steps\n", fire->n_neg_max));
          tao->reason = TAO_DIVERGED_USER;
          break;
        }
        ++fire->stats.backoffs;
        if (!(fire->initial_delay && tao->niter < fire->n_delay)) {
          if (dt * fire->f_dec >= fire->dt_min) dt *= fire->f_dec;
          alpha = fire->alpha_start;
        }
        uphill = PETSC_TRUE;
      }
    }

    // Semi-implicit Euler: v += dt F, then mix v towards F: v = (1-alpha) v + alpha |v| F/|F|.
    PetscReal vnorm, step;
    PetscCall(VelocityPass(g, v, dx, dt, uphill, fire->local_power, block, &vnorm, &fire->stats.node_restarts));
    const PetscReal mix = e.gnorm > 0.0 ? alpha * vnorm / e.gnorm : 0.0;
    PetscCall(MixingPass(g, v, dx, dt, e.gnorm > 0.0 ? alpha : 0.0, mix, block, &step));

    // Safeguard: no node moves more than max_step in one iteration (backtrack included).
    if (step > fire->max_step) {
      const PetscReal s = fire->max_step / step;
      PetscCall(VecScale(dx, s));
      PetscCall(VecScale(v, s));
      step = fire->max_step;
      ++fire->stats.displacement_limited_steps;
    }
    PetscCall(VecAXPY(x, 1.0, dx));

    PetscCall(Evaluate(tao, v, block, &e));
    ++tao->niter;
    if (tao->reason == TAO_CONTINUE_ITERATING) PetscCall(ReportIterate(tao, e.f, e.gnorm, step));
  }
  fire->stats.final_dt = dt;
  PetscFunctionReturn(0);
}

PetscErrorCode TaoSetUp_FIRE(Tao tao)
{
  TaoFire *fire = static_cast<TaoFire *>(tao->data);

  PetscFunctionBegin;
  if (!tao->gradient) PetscCall(VecDuplicate(tao->solution, &tao->gradient));
  if (!tao->stepdirection) PetscCall(VecDuplicate(tao->solution, &tao->stepdirection));
  if (!fire->v) PetscCall(VecDuplicate(tao->solution, &fire->v));
  PetscFunctionReturn(0);
}

PetscErrorCode TaoDestroy_FIRE(Tao tao)
{
  TaoFire *fire = static_cast<TaoFire *>(tao->data);

  PetscFunctionBegin;
  PetscCall(VecDestroy(&fire->v));
  PetscCall(PetscFree(tao->data));
  PetscFunctionReturn(0);
}

PetscErrorCode TaoSetFromOptions_FIRE(Tao tao, PetscOptionItems *PetscOptionsObject)
{
  TaoFire *fire = static_cast<TaoFire *>(tao->data);
  MPI_Comm comm = PetscObjectComm((PetscObject)tao);
  PetscBool set;

  PetscFunctionBegin;
  PetscOptionsHeadBegin(PetscOptionsObject, "FIRE 2.0 method for unconstrained optimization");
  PetscCall(PetscOptionsReal("-tao_fire_dt_max", "Largest time step", "", fire->dt_max, &fire->dt_max, nullptr));
  if (!fire->dt_start_set) fire->dt_start = fire->dt_max / 3.0;
  if (!fire->dt_min_set) fire->dt_min = 0.02 * fire->dt_max;
  PetscCall(PetscOptionsReal("-tao_fire_dt_start", "Initial time step (default dt_max/3)", "", fire->dt_start, &fire->dt_start, &set));
  if (set) fire->dt_start_set = PETSC_TRUE;
  PetscCall(PetscOptionsReal("-tao_fire_dt_min", "Smallest time step (default 0.02 dt_max)", "", fire->dt_min, &fire->dt_min, &set));
  if (set) fire->dt_min_set = PETSC_TRUE;
  PetscCall(PetscOptionsInt("-tao_fire_n_delay", "Downhill steps before dt may grow", "", fire->n_delay, &fire->n_delay, nullptr));
  PetscCall(PetscOptionsReal("-tao_fire_f_inc", "Time-step growth factor", "", fire->f_inc, &fire->f_inc, nullptr));
  PetscCall(PetscOptionsReal("-tao_fire_f_dec", "Time-step shrink factor after an uphill step", "", fire->f_dec, &fire->f_dec, nullptr));
  PetscCall(PetscOptionsReal("-tao_fire_alpha_start", "Initial velocity-mixing coefficient", "", fire->alpha_start, &fire->alpha_start, nullptr));
  PetscCall(PetscOptionsReal("-tao_fire_f_alpha", "Decay factor of the mixing coefficient", "", fire->f_alpha, &fire->f_alpha, nullptr));
  PetscCall(PetscOptionsInt("-tao_fire_n_neg_max", "Consecutive uphill steps before giving up", "", fire->n_neg_max, &fire->n_neg_max, nullptr));
  PetscCall(PetscOptionsBool("-tao_fire_initial_delay", "Keep dt during the first n_delay steps", "", fire->initial_delay, &fire->initial_delay, nullptr));
  PetscCall(PetscOptionsBool("-tao_fire_local_power", "Power test per node: only the nodes that move uphill restart, the whole system when most nodes do (for objectives with kinks)", "", fire->local_power, &fire->local_power, nullptr));
  PetscCall(PetscOptionsReal("-tao_fire_max_step", "Largest displacement of a node (3 entries) per step", "", fire->max_step, &fire->max_step, nullptr));
  PetscOptionsHeadEnd();

  PetscCheck(fire->dt_max > 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-tao_fire_dt_max must be > 0, got %g", (double)fire->dt_max);
  PetscCheck(fire->dt_start > 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-tao_fire_dt_start must be > 0, got %g", (double)fire->dt_start);
  PetscCheck(fire->dt_min > 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-tao_fire_dt_min must be > 0, got %g", (double)fire->dt_min);
  PetscCheck(fire->dt_min <= fire->dt_start && fire->dt_start <= fire->dt_max, comm, PETSC_ERR_ARG_OUTOFRANGE, "-tao_fire_dt_start must lie in [-tao_fire_dt_min, -tao_fire_dt_max], got %g not in [%g, %g]", (double)fire->dt_start, (double)fire->dt_min, (double)fire->dt_max);
  PetscCheck(fire->n_delay >= 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-tao_fire_n_delay must be >= 0, got %" PetscInt_FMT, fire->n_delay);
  PetscCheck(fire->f_inc > 1, comm, PETSC_ERR_ARG_OUTOFRANGE, "-tao_fire_f_inc must be > 1, got %g", (double)fire->f_inc);
  PetscCheck(fire->f_dec > 0 && fire->f_dec < 1, comm, PETSC_ERR_ARG_OUTOFRANGE, "-tao_fire_f_dec must be in (0, 1), got %g", (double)fire->f_dec);
  PetscCheck(fire->alpha_start > 0 && fire->alpha_start < 1, comm, PETSC_ERR_ARG_OUTOFRANGE, "-tao_fire_alpha_start must be in (0, 1), got %g", (double)fire->alpha_start);
  PetscCheck(fire->f_alpha > 0 && fire->f_alpha <= 1, comm, PETSC_ERR_ARG_OUTOFRANGE, "-tao_fire_f_alpha must be in (0, 1], got %g", (double)fire->f_alpha);
  PetscCheck(fire->n_neg_max >= 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-tao_fire_n_neg_max must be >= 0, got %" PetscInt_FMT, fire->n_neg_max);
  PetscCheck(fire->max_step > 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-tao_fire_max_step must be > 0, got %g", (double)fire->max_step);
  PetscFunctionReturn(0);
}

PetscErrorCode TaoView_FIRE(Tao tao, PetscViewer viewer)
{
  const TaoFire *fire = static_cast<TaoFire *>(tao->data);
  PetscBool isascii;

  PetscFunctionBegin;
  PetscCall(PetscObjectTypeCompare((PetscObject)viewer, PETSCVIEWERASCII, &isascii));
  if (!isascii) PetscFunctionReturn(0);
  PetscCall(PetscViewerASCIIPushTab(viewer));
  PetscCall(PetscViewerASCIIPrintf(viewer, "FIRE 2.0: dt_start %g, dt_min %g, dt_max %g, f_inc %g, f_dec %g\n", (double)fire->dt_start, (double)fire->dt_min, (double)fire->dt_max, (double)fire->f_inc, (double)fire->f_dec));
  PetscCall(PetscViewerASCIIPrintf(viewer, "  alpha_start %g, f_alpha %g, n_delay %" PetscInt_FMT ", n_neg_max %" PetscInt_FMT ", initial_delay %s, max_step %g, local_power %s\n", (double)fire->alpha_start, (double)fire->f_alpha, fire->n_delay, fire->n_neg_max, PetscBools[fire->initial_delay], (double)fire->max_step, PetscBools[fire->local_power]));
  PetscCall(PetscViewerASCIIPrintf(viewer, "Last solve: %" PetscInt_FMT " backoffs, %" PetscInt_FMT " single-node restarts, %" PetscInt_FMT " displacement-limited steps, final dt %g\n", fire->stats.backoffs, fire->stats.node_restarts, fire->stats.displacement_limited_steps, (double)fire->stats.final_dt));
  PetscCall(PetscViewerASCIIPopTab(viewer));
  PetscFunctionReturn(0);
}

PetscErrorCode TaoCreate_FIRE(Tao tao)
{
  TaoFire *fire = nullptr;

  PetscFunctionBegin;
  PetscCall(PetscNew(&fire));
  fire->dt_max        = 0.015;
  fire->dt_start      = fire->dt_max / 3.0;
  fire->dt_min        = 0.02 * fire->dt_max;
  fire->f_inc         = 1.1;
  fire->f_dec         = 0.5;
  fire->alpha_start   = 0.25;
  fire->f_alpha       = 0.99;
  fire->max_step      = 0.1;
  fire->n_delay       = 20;
  fire->n_neg_max     = 2000;
  fire->initial_delay = PETSC_TRUE;
  fire->stats         = FireStats{0, 0, 0, fire->dt_start};
  tao->data           = fire;

  tao->ops->setup          = TaoSetUp_FIRE;
  tao->ops->solve          = TaoSolve_FIRE;
  tao->ops->setfromoptions = TaoSetFromOptions_FIRE;
  tao->ops->view           = TaoView_FIRE;
  tao->ops->destroy        = TaoDestroy_FIRE;

  SetGradientSolverDefaults(tao, 1000000); // many cheap iterations
  PetscFunctionReturn(0);
}

} // namespace

PetscErrorCode RegisterFireTao()
{
  PetscFunctionBegin;
  PetscCall(TaoRegister(kFireType, TaoCreate_FIRE)); // re-registering replaces the entry
  PetscFunctionReturn(0);
}

PetscErrorCode TaoFireSetObjectiveUnchanged(Tao tao)
{
  PetscBool isfire;

  PetscFunctionBegin;
  PetscCall(PetscObjectTypeCompare((PetscObject)tao, kFireType, &isfire));
  if (isfire) static_cast<TaoFire *>(tao->data)->objective_unchanged = PETSC_TRUE;
  PetscFunctionReturn(0);
}

namespace {
// The Tao as FIRE's data; errors (naming the function) if it is of another type.
PetscErrorCode FireData(Tao tao, const char *function, TaoFire **fire)
{
  PetscBool isfire;

  PetscFunctionBegin;
  PetscCall(PetscObjectTypeCompare((PetscObject)tao, kFireType, &isfire));
  PetscCheck(isfire, PetscObjectComm((PetscObject)tao), PETSC_ERR_ARG_WRONG, "%s() needs a Tao of type fire, not %s", function, ((PetscObject)tao)->type_name ? ((PetscObject)tao)->type_name : "(type not set)");
  *fire = static_cast<TaoFire *>(tao->data);
  PetscFunctionReturn(0);
}
} // namespace

PetscErrorCode TaoFireSetLocalPower(Tao tao, PetscBool local_power)
{
  PetscBool isfire;

  PetscFunctionBegin;
  PetscCall(PetscObjectTypeCompare((PetscObject)tao, kFireType, &isfire));
  if (isfire) static_cast<TaoFire *>(tao->data)->local_power = local_power;
  PetscFunctionReturn(0);
}

PetscErrorCode TaoFireGetLocalPower(Tao tao, PetscBool *local_power)
{
  TaoFire *fire = nullptr;

  PetscFunctionBegin;
  PetscCall(FireData(tao, "TaoFireGetLocalPower", &fire));
  *local_power = fire->local_power;
  PetscFunctionReturn(0);
}

PetscErrorCode TaoFireGetStats(Tao tao, FireStats *stats)
{
  TaoFire *fire = nullptr;

  PetscFunctionBegin;
  PetscCall(FireData(tao, "TaoFireGetStats", &fire));
  *stats = fire->stats;
  PetscFunctionReturn(0);
}

} // namespace sf
