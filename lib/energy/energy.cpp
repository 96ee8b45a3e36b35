#include "energy/energy.hpp"

#include <algorithm>
#include <cmath>

namespace sf {

Energy::Energy(Box box, std::vector<std::unique_ptr<Term>> terms, DofLayout layout, std::vector<double> positions)
  : box_(box), terms_(std::move(terms)), layout_(std::move(layout)), x_(std::move(positions)), g_(x_.size(), 0.0)
{
}

PetscErrorCode Energy::create_vector(Vec *X) const
{
  PetscFunctionBeginUser;
  PetscCall(VecCreateSeq(PETSC_COMM_SELF, layout_.num_dofs(), X));
  PetscCall(VecSetBlockSize(*X, 3));
  PetscFunctionReturn(0);
}

PetscErrorCode Energy::scatter(Vec X)
{
  const PetscScalar *a;
  PetscFunctionBeginUser;
  PetscCall(VecGetArrayRead(X, &a));
  for (const DofRun &r : layout_.runs) std::copy_n(a + 3 * r.first_block, 3 * r.count, &x_[3 * r.first_node]);
  PetscCall(VecRestoreArrayRead(X, &a));
  PetscFunctionReturn(0);
}

PetscErrorCode Energy::gather(Vec X) const
{
  PetscScalar *a;
  PetscFunctionBeginUser;
  PetscCall(VecGetArrayWrite(X, &a));
  for (const DofRun &r : layout_.runs) std::copy_n(&x_[3 * r.first_node], 3 * r.count, a + 3 * r.first_block);
  PetscCall(VecRestoreArrayWrite(X, &a));
  PetscFunctionReturn(0);
}

PetscErrorCode Energy::objective(Vec X, PetscReal *f)
{
  PetscFunctionBeginUser;
  PetscCall(scatter(X));
  double e = 0;
  for (const auto &t : terms_) e += t->energy(box_, x_.data());
  ++evaluations_;
  PetscCall(check_finite(e, nullptr));
  *f = e;
  PetscFunctionReturn(0);
}

PetscErrorCode Energy::objective_gradient(Vec X, PetscReal *f, Vec G)
{
  PetscScalar *ga;
  PetscFunctionBeginUser;
  PetscCall(scatter(X));
  std::fill(g_.begin(), g_.end(), 0.0);
  double e = 0;
  for (const auto &t : terms_) e += t->energy_gradient(box_, x_.data(), g_.data());
  ++evaluations_;
  PetscCall(VecGetArrayWrite(G, &ga));
  for (const DofRun &r : layout_.runs) std::copy_n(&g_[3 * r.first_node], 3 * r.count, ga + 3 * r.first_block);
  PetscCall(VecRestoreArrayWrite(G, &ga));
  PetscCall(check_finite(e, g_.data()));
  *f = e;
  PetscFunctionReturn(0);
}

PetscErrorCode Energy::check_finite(double total, const double *g)
{
  PetscFunctionBeginUser;
  bool finite = std::isfinite(total);
  if (finite && g) {
    // A NaN or Inf entry makes its partial sum non-finite; sixteen sums keep the adds independent
    // (four vector chains).
    constexpr std::size_t kSums = 16;
    double s[kSums] = {};
    const std::size_t n = g_.size();
    std::size_t i = 0;
    for (; i + kSums <= n; i += kSums)
      for (std::size_t k = 0; k < kSums; ++k) s[k] += g_[i + k];
    for (; i < n; ++i) s[0] += g_[i];
    double total_g = 0;
    for (double v : s) total_g += v;
    finite = std::isfinite(total_g);
  }
  if (finite) PetscFunctionReturn(0);
  // Locate the first term whose energy or gradient is not finite.
  std::vector<double> gt(x_.size());
  for (const auto &t : terms_) {
    std::fill(gt.begin(), gt.end(), 0.0);
    const double e = t->energy_gradient(box_, x_.data(), gt.data());
    const bool bad_g = std::any_of(gt.begin(), gt.end(), [](double v) { return !std::isfinite(v); });
    if (!std::isfinite(e) || bad_g) {
      // A fused term names its parts whose energies are not finite.
      std::vector<PartEnergy> parts;
      t->part_energies(box_, x_.data(), parts);
      std::string bad_parts;
      for (const PartEnergy &p : parts)
        if (p.name != t->name() && !std::isfinite(p.energy)) bad_parts += (bad_parts.empty() ? "" : ", ") + std::string(p.name);
      const std::string where = std::string(t->name()) + (bad_parts.empty() ? "" : " (part " + bad_parts + ")");
      SETERRQ(PETSC_COMM_SELF, PETSC_ERR_FP, "non-finite %s (energy %g) in term %s during %s, energy evaluation %ld",
              bad_g ? "gradient" : "energy", e, where.c_str(), context_.c_str(), evaluations_);
    }
  }
  SETERRQ(PETSC_COMM_SELF, PETSC_ERR_FP, "non-finite energy %g during %s, energy evaluation %ld", total, context_.c_str(),
          evaluations_);
}

PetscErrorCode Energy::hessian(Vec X, Mat H)
{
  PetscFunctionBeginUser;
  PetscCall(scatter(X));
  const Term *nonfinite = nullptr; // the first term that emitted a NaN or Inf block
  sink_.clear_nonfinite();
  PetscCall(sink_.assemble(H, layout_.dof_of_node.data(), [&](HessianSink &sink) {
    for (const auto &t : terms_) {
      t->add_hessian(box_, x_.data(), sink);
      if (sink.nonfinite() && !nonfinite) nonfinite = t.get();
    }
  }));
  PetscCheck(!nonfinite, PETSC_COMM_SELF, PETSC_ERR_FP, "non-finite Hessian in term %s during %s, after energy evaluation %ld",
             nonfinite ? std::string(nonfinite->name()).c_str() : "", context_.c_str(), evaluations_);
  if (hessian_shift_ != 0) PetscCall(MatShift(H, hessian_shift_));
  PetscFunctionReturn(0);
}

PetscErrorCode Energy::create_hessian(Mat *H) const
{
  PetscFunctionBeginUser;
  sink_.forget();
  const int n = layout_.num_blocks();
  std::vector<std::array<int, 2>> pairs;
  for (const auto &t : terms_) t->coupled_nodes(pairs);
  // Block pattern: the diagonal plus both orientations of every coupled DOF pair.
  std::vector<std::array<int, 2>> blocks;
  blocks.reserve(2 * pairs.size() + n);
  for (int d = 0; d < n; ++d) blocks.push_back({d, d});
  for (const auto &p : pairs) {
    const int a = layout_.dof_of_node[p[0]], b = layout_.dof_of_node[p[1]];
    if (a < 0 || b < 0 || a == b) continue;
    blocks.push_back({a, b});
    blocks.push_back({b, a});
  }
  std::sort(blocks.begin(), blocks.end());
  blocks.erase(std::unique(blocks.begin(), blocks.end()), blocks.end());
  std::vector<PetscInt> nnz(n, 0), nnz_upper(n, 0), zero(n, 0);
  for (const auto &b : blocks) {
    ++nnz[b[0]];
    if (b[1] >= b[0]) ++nnz_upper[b[0]];
  }
  PetscCall(MatCreate(PETSC_COMM_SELF, H));
  PetscCall(MatSetSizes(*H, 3 * n, 3 * n, 3 * n, 3 * n));
  PetscCall(MatSetBlockSize(*H, 3));
  PetscCall(MatSetType(*H, MATAIJ));
  PetscCall(MatSetOptionsPrefix(*H, "hessian_"));
  PetscCall(MatSetFromOptions(*H));
  PetscCall(MatXAIJSetPreallocation(*H, 3, nnz.data(), zero.data(), nnz_upper.data(), zero.data()));
  PetscCall(MatSetOption(*H, MAT_NEW_NONZERO_ALLOCATION_ERR, PETSC_TRUE));
  PetscCall(MatSetOption(*H, MAT_SYMMETRIC, PETSC_TRUE));
  PetscCall(MatSetOption(*H, MAT_SYMMETRY_ETERNAL, PETSC_TRUE));
  PetscBool sbaij;
  PetscCall(PetscObjectTypeCompareAny((PetscObject)*H, &sbaij, MATSEQSBAIJ, MATSBAIJ, ""));
  if (sbaij) PetscCall(MatSetOption(*H, MAT_IGNORE_LOWER_TRIANGULAR, PETSC_TRUE));
  PetscFunctionReturn(0);
}

double Energy::group_energy(TermGroup group, const double *x) const
{
  double e = 0;
  for (const auto &t : terms_)
    if (t->group() == group) e += t->energy(box_, x);
  return e;
}

double Energy::term_energy(std::string_view name) const
{
  double e = 0;
  std::vector<PartEnergy> parts;
  for (const auto &t : terms_) t->part_energies(box_, x_.data(), parts);
  for (const PartEnergy &p : parts)
    if (p.name == name) e += p.energy;
  return e;
}

PetscErrorCode TaoEnergyObjective(Tao, Vec X, PetscReal *f, void *ctx) { return static_cast<Energy *>(ctx)->objective(X, f); }
PetscErrorCode TaoEnergyObjectiveGradient(Tao, Vec X, PetscReal *f, Vec G, void *ctx)
{
  return static_cast<Energy *>(ctx)->objective_gradient(X, f, G);
}
PetscErrorCode TaoEnergyHessian(Tao, Vec X, Mat H, Mat, void *ctx) { return static_cast<Energy *>(ctx)->hessian(X, H); }

} // namespace sf
