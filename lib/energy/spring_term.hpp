#pragma once
// Harmonic springs (k/2)(l - l0)^2 between node pairs: fiber stretching, inclusion bonds.
#include <string>

#include "energy/fiber_kernels.hpp"
#include "energy/term.hpp"

namespace sf {

// d^2/dd^2 of (k/2)(|d| - l0)^2 as a row-major 3x3 block: k [u u^T + (1 - l0/l)(I - u u^T)]
// with l = |d| and u = d / l.
inline void spring_block(double k, Vec3 d, double rest, double *block)
{
  const double l = norm(d), t = 1.0 - rest / l;
  const Vec3 u = (1.0 / l) * d;
  for (int p = 0; p < 3; ++p)
    for (int q = 0; q < 3; ++q) block[3 * p + q] = k * ((1.0 - t) * u[p] * u[q] + (p == q ? t : 0.0));
}

class SpringTerm final : public Term {
public:
  SpringTerm(std::string name, TermGroup group, std::vector<std::array<int, 2>> pairs, double stiffness,
             std::vector<double> rest_lengths);
  std::string_view name() const override { return name_; }
  TermGroup group() const override { return group_; }
  double energy(const Box &box, const double *x) const override;
  double energy_gradient(const Box &box, const double *x, double *g) const override;
  void coupled_nodes(std::vector<std::array<int, 2>> &pairs) const override;
  void add_hessian(const Box &box, const double *x, HessianSink &sink) const override;

  // Sums over springs of the signed axial force T = k (l - l0) and of T l (virial trace).
  void tension_sums(const Box &box, const double *x, double *sum_t, double *sum_tl) const;
  const std::vector<std::array<int, 2>> &pairs() const { return pairs_; }
  const std::vector<double> &rest_lengths() const { return rest_; }
  // Rest lengths change only between or inside solves of an active protocol (linkers).
  std::vector<double> &rest_lengths() { return rest_; }
  // Current length (minimum image) of spring b, and of every spring into out[0 .. size()).
  double length(const Box &box, const double *x, std::size_t b) const
  {
    return norm(box.delta(load(x, pairs_[b][0]), load(x, pairs_[b][1])));
  }
  void lengths(const Box &box, const double *x, double *out) const;
  std::size_t size() const { return pairs_.size(); }
  double stiffness() const { return k_; }

private:
  std::string name_;
  TermGroup group_;
  std::vector<std::array<int, 2>> pairs_;
  double k_;
  std::vector<double> rest_;
  ElementTable<2> table_;             // roles in the order j, i (as the scalar loop added them)
  mutable ElementScratch<2> scratch_; // of energy_gradient
};

} // namespace sf
