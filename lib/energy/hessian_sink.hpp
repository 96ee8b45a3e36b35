#pragma once
// Receives the 3x3 Hessian blocks of the terms. The first assembly of a topology inserts them
// with MatSetValuesBlocked and records the sequence of (row, column) blocks; later assemblies
// of a SeqAIJ matrix add each block straight into the value array at offsets looked up once,
// so re-assembly costs a pass over the elements and nothing else.
#include <petscmat.h>

#include <array>
#include <cmath>
#include <vector>

namespace sf {

class HessianSink {
public:
  // Block d^2E / dx_a dx_b (row-major 3x3) for nodes a and b; non-DOF nodes are dropped.
  void add(int a, int b, const double *block)
  {
    double sum = 0;
    for (int k = 0; k < 9; ++k) sum += block[k];
    if (!std::isfinite(sum)) nonfinite_ = true;
    if (values_) {
      const int *base = &offsets_[3 * cursor_++];
      if (base[0] < 0) return;
      for (int p = 0; p < 3; ++p)
        for (int q = 0; q < 3; ++q) values_[base[p] + q] += block[3 * p + q];
      return;
    }
    const PetscInt row = dof_[a], col = dof_[b];
    sequence_.push_back({row, col});
    if (row >= 0 && col >= 0 && !error_) error_ = MatSetValuesBlocked(matrix_, 1, &row, 1, &col, block, ADD_VALUES);
  }

  // Whether a block emitted since the last clear_nonfinite() held NaN or Inf.
  bool nonfinite() const { return nonfinite_; }
  void clear_nonfinite() { nonfinite_ = false; }

  // A new matrix or a changed set of terms: the next assembly records the order afresh (a
  // freed Mat's address can be reused by the next one, so identity alone cannot tell).
  void forget() { matrix_ = nullptr; }

  // Assembles H from scratch (recording) or in place (fast path), calling fill(sink).
  template <class Fill> PetscErrorCode assemble(Mat H, const int *dof, Fill &&fill)
  {
    PetscFunctionBeginUser;
    if (H != matrix_) reset(H, dof);
    if (fast_) {
      PetscCall(MatSeqAIJGetArray(H, &values_));
      PetscCall(PetscArrayzero(values_, nonzeros_));
      cursor_ = 0;
      fill(*this);
      PetscCall(MatSeqAIJRestoreArray(H, &values_));
      values_ = nullptr;
      PetscCheck(cursor_ == sequence_.size(), PETSC_COMM_SELF, PETSC_ERR_PLIB,
                 "Hessian terms emitted %zu blocks, expected %zu: the topology changed without a new Hessian", cursor_,
                 sequence_.size());
    } else {
      sequence_.clear();
      PetscCall(MatZeroEntries(H));
      fill(*this);
      PetscCall(error_);
    }
    PetscCall(MatAssemblyBegin(H, MAT_FINAL_ASSEMBLY));
    PetscCall(MatAssemblyEnd(H, MAT_FINAL_ASSEMBLY));
    if (!fast_) PetscCall(prepare_fast_path());
    PetscFunctionReturn(0);
  }

private:
  void reset(Mat H, const int *dof)
  {
    matrix_ = H;
    dof_ = dof;
    fast_ = false;
    sequence_.clear();
  }
  PetscErrorCode prepare_fast_path();

  Mat matrix_ = nullptr;
  const int *dof_ = nullptr;
  bool fast_ = false;
  PetscErrorCode error_ = 0;
  bool nonfinite_ = false;
  std::vector<std::array<PetscInt, 2>> sequence_; // recorded (row, column) blocks
  std::vector<int> offsets_;                       // 3 per block: start of rows 3r, 3r+1, 3r+2
  PetscScalar *values_ = nullptr;
  std::size_t cursor_ = 0;
  PetscInt nonzeros_ = 0;
};

} // namespace sf
