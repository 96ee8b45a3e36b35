#pragma once
// Sparse Cholesky (CHOLMOD, supernodal LL^T) of a symmetric matrix that may be indefinite:
// a factorisation either succeeds, proving the matrix positive definite, or reports that it
// is not. Used by the shifted Newton solver and to certify relaxed states as minima.
#include <petscmat.h>

namespace sf {

class ShiftedCholesky {
public:
  ShiftedCholesky() = default;
  ShiftedCholesky(const ShiftedCholesky &) = delete;
  ShiftedCholesky &operator=(const ShiftedCholesky &) = delete;
  ~ShiftedCholesky();
  // Factors A; *definite is false (and nothing can be solved) when A is not positive definite.
  // The symbolic analysis is redone only when A or its nonzero pattern changes.
  PetscErrorCode factor(Mat A, PetscBool *definite);
  PetscErrorCode solve(Vec b, Vec x) const { return MatSolve(factor_, b, x); }
  PetscInt attempts() const { return attempts_; }
  PetscInt failures() const { return failures_; }
  void reset_counts() { attempts_ = failures_ = 0; }

private:
  PetscErrorCode analyse(Mat A);
  Mat factor_ = nullptr, analysed_ = nullptr;
  PetscObjectState analysed_state_ = 0;
  PetscInt attempts_ = 0, failures_ = 0;
};

// Certificate of a minimum: the smallest eps in {start, 10 start, ..., 1} for which H + eps I
// is positive definite, so that lambda_min(H) > -eps; H is left shifted by that eps. Returns
// +inf in *bound if even eps = 1 fails (a clear saddle).
PetscErrorCode CurvatureBound(ShiftedCholesky &cholesky, Mat H, PetscReal start, PetscReal *bound);

} // namespace sf
