#include "solve/shifted_cholesky.hpp"

namespace sf {
namespace {

// Puts name = value in the options database unless the user gave name.
PetscErrorCode SetDefaultOption(const char *name, const char *value)
{
  PetscBool given;

  PetscFunctionBegin;
  PetscCall(PetscOptionsHasName(nullptr, nullptr, name, &given));
  if (!given) PetscCall(PetscOptionsSetValue(nullptr, name, value));
  PetscFunctionReturn(0);
}

} // namespace

ShiftedCholesky::~ShiftedCholesky() { (void)MatDestroy(&factor_); }

PetscErrorCode ShiftedCholesky::analyse(Mat A)
{
  PetscObjectState state;
  IS rperm, cperm;
  MatFactorInfo info;

  PetscFunctionBegin;
  PetscCall(MatGetNonzeroState(A, &state));
  if (factor_ && analysed_ == A && analysed_state_ == state) PetscFunctionReturn(0);
  PetscCall(MatDestroy(&factor_));
  // Supernodal (LL^T) always: CHOLMOD's simplicial LDL^T, its choice for small or very
  // sparse matrices, factors indefinite matrices without complaint. Failed factorisations
  // are expected here, so CHOLMOD's own warnings are off unless asked for.
  PetscCall(SetDefaultOption("-mat_cholmod_supernodal_switch", "0"));
  PetscCall(SetDefaultOption("-mat_cholmod_print", "0"));
  PetscCall(MatGetFactor(A, MATSOLVERCHOLMOD, MAT_FACTOR_CHOLESKY, &factor_));
  PetscCall(MatGetOrdering(A, MATORDERINGNATURAL, &rperm, &cperm)); // CHOLMOD orders itself
  PetscCall(MatFactorInfoInitialize(&info));
  PetscCall(MatCholeskyFactorSymbolic(factor_, A, rperm, &info));
  PetscCall(ISDestroy(&rperm));
  PetscCall(ISDestroy(&cperm));
  analysed_ = A;
  analysed_state_ = state;
  PetscFunctionReturn(0);
}

PetscErrorCode ShiftedCholesky::factor(Mat A, PetscBool *definite)
{
  MatFactorInfo info;
  PetscErrorCode ierr;

  PetscFunctionBegin;
  PetscCall(analyse(A));
  PetscCall(MatFactorInfoInitialize(&info));
  ++attempts_;
  PetscCall(PetscPushErrorHandler(PetscReturnErrorHandler, nullptr));
  ierr = MatCholeskyFactorNumeric(factor_, A, &info);
  PetscCall(PetscPopErrorHandler());
  *definite = (PetscBool)(ierr == 0);
  if (ierr == PETSC_ERR_MAT_CH_ZRPVT) ++failures_;
  else PetscCall(ierr);
  PetscFunctionReturn(0);
}

PetscErrorCode CurvatureBound(ShiftedCholesky &cholesky, Mat H, PetscReal start, PetscReal *bound)
{
  PetscReal applied = 0.0;
  PetscBool definite = PETSC_FALSE;

  PetscFunctionBegin;
  for (PetscReal eps = start; eps <= 1.0 + 1e-9 && !definite; eps *= 10.0) {
    PetscCall(MatShift(H, eps - applied));
    applied = eps;
    PetscCall(cholesky.factor(H, &definite));
  }
  *bound = definite ? applied : PETSC_INFINITY;
  PetscFunctionReturn(0);
}

} // namespace sf
