#include "energy/hessian_sink.hpp"

#include <algorithm>

namespace sf {

PetscErrorCode HessianSink::prepare_fast_path()
{
  PetscBool aij;
  PetscFunctionBeginUser;
  PetscCall(PetscObjectTypeCompare((PetscObject)matrix_, MATSEQAIJ, &aij));
  if (!aij) PetscFunctionReturn(0); // other formats keep MatSetValuesBlocked
  PetscInt n;
  const PetscInt *ia, *ja;
  PetscBool done;
  PetscCall(MatGetRowIJ(matrix_, 0, PETSC_FALSE, PETSC_FALSE, &n, &ia, &ja, &done));
  PetscCheck(done, PETSC_COMM_SELF, PETSC_ERR_SUP, "cannot access the Hessian's row structure");
  offsets_.assign(3 * sequence_.size(), -1);
  for (std::size_t s = 0; s < sequence_.size(); ++s) {
    const auto [row, col] = sequence_[s];
    if (row < 0 || col < 0) continue;
    for (int p = 0; p < 3; ++p) {
      const PetscInt r = 3 * row + p;
      const PetscInt *at = std::lower_bound(ja + ia[r], ja + ia[r + 1], 3 * col);
      PetscCheck(at + 2 < ja + ia[r + 1] && at[0] == 3 * col && at[2] == 3 * col + 2, PETSC_COMM_SELF, PETSC_ERR_PLIB,
                 "Hessian block (%" PetscInt_FMT ", %" PetscInt_FMT ") is not stored densely", row, col);
      offsets_[3 * s + p] = static_cast<int>(at - ja);
    }
  }
  nonzeros_ = ia[n];
  PetscCall(MatRestoreRowIJ(matrix_, 0, PETSC_FALSE, PETSC_FALSE, &n, &ia, &ja, &done));
  fast_ = true;
  PetscFunctionReturn(0);
}

} // namespace sf
