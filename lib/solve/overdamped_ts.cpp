#include "solve/overdamped_ts.hpp"

#include <algorithm>

namespace sf {
namespace {

struct Flow {
  Energy *energy;
  double mu;
  Vec g;
  double last_energy;
  OverdampedStats *stats;
};

// F(r) = -mu grad E(r)
PetscErrorCode Velocity(TS, PetscReal, Vec X, Vec F, void *ctx)
{
  auto *flow = static_cast<Flow *>(ctx);
  PetscReal e;
  PetscFunctionBeginUser;
  PetscCall(flow->energy->objective_gradient(X, &e, F));
  PetscCall(VecScale(F, -flow->mu));
  PetscFunctionReturn(0);
}

// dF/dr = -mu H
PetscErrorCode VelocityJacobian(TS, PetscReal, Vec X, Mat J, Mat P, void *ctx)
{
  auto *flow = static_cast<Flow *>(ctx);
  PetscFunctionBeginUser;
  PetscCall(flow->energy->hessian(X, J));
  PetscCall(MatScale(J, -flow->mu));
  if (P != J) PetscCall(MatCopy(J, P, SAME_NONZERO_PATTERN));
  PetscFunctionReturn(0);
}

// After every accepted step: the energy there, for the largest rise between steps.
PetscErrorCode AfterStep(TS ts)
{
  Flow *flow;
  Vec x;
  PetscReal e;
  PetscFunctionBeginUser;
  PetscCall(TSGetApplicationContext(ts, &flow));
  PetscCall(TSGetSolution(ts, &x));
  PetscCall(flow->energy->objective_gradient(x, &e, flow->g));
  flow->stats->max_increase = std::max(flow->stats->max_increase, e - flow->last_energy);
  flow->last_energy = e;
  PetscFunctionReturn(0);
}

} // namespace

PetscErrorCode create_overdamped_ts(TS *ts)
{
  PetscFunctionBeginUser;
  PetscCall(TSCreate(PETSC_COMM_SELF, ts));
  PetscCall(TSSetOptionsPrefix(*ts, "overdamped_"));
  PetscCall(TSSetProblemType(*ts, TS_NONLINEAR));
  PetscCall(TSSetType(*ts, TSRK));
  PetscFunctionReturn(0);
}

PetscErrorCode advance_overdamped_ts(Energy &energy, double mu, double dt, double duration, OverdampedStats *stats)
{
  TS ts;
  Vec x;
  Mat J = nullptr;
  PetscLogDouble t0, t1;
  PetscInt steps;
  PetscFunctionBeginUser;
  PetscCall(PetscTime(&t0));
  PetscCall(energy.create_vector(&x));
  Flow flow{&energy, mu, nullptr, 0.0, stats};
  PetscCall(VecDuplicate(x, &flow.g));
  PetscCall(energy.gather(x));
  PetscCall(energy.objective_gradient(x, &flow.last_energy, flow.g));
  *stats = OverdampedStats{0, flow.last_energy, flow.last_energy, 0.0, 0.0};
  PetscCall(create_overdamped_ts(&ts));
  PetscCall(TSSetApplicationContext(ts, &flow));
  PetscCall(TSSetRHSFunction(ts, nullptr, Velocity, &flow));
  PetscCall(TSSetPostStep(ts, AfterStep));
  PetscCall(TSSetTime(ts, 0.0));
  PetscCall(TSSetTimeStep(ts, dt));
  PetscCall(TSSetMaxTime(ts, duration));
  PetscCall(TSSetMaxSteps(ts, PETSC_MAX_INT));
  PetscCall(TSSetExactFinalTime(ts, TS_EXACTFINALTIME_MATCHSTEP));
  PetscCall(TSSetFromOptions(ts));
  PetscBool explicit_type;
  PetscCall(PetscObjectTypeCompareAny((PetscObject)ts, &explicit_type, TSRK, TSEULER, TSSSP, ""));
  if (!explicit_type) { // implicit and Rosenbrock types need the Jacobian
    PetscCall(energy.create_hessian(&J));
    PetscCall(TSSetRHSJacobian(ts, J, J, VelocityJacobian, &flow));
  }
  PetscCall(TSSolve(ts, x));
  PetscCall(TSGetStepNumber(ts, &steps));
  PetscCall(energy.objective_gradient(x, &stats->energy_end, flow.g)); // leaves positions() at x
  stats->steps = steps;
  PetscCall(TSDestroy(&ts));
  PetscCall(MatDestroy(&J));
  PetscCall(VecDestroy(&flow.g));
  PetscCall(VecDestroy(&x));
  PetscCall(PetscTime(&t1));
  stats->seconds = t1 - t0;
  PetscFunctionReturn(0);
}

} // namespace sf
