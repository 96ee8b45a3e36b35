#include "energy/spring_term.hpp"

#include <cmath>

#include "core/error.hpp"

namespace sf {

SpringTerm::SpringTerm(std::string name, TermGroup group, std::vector<std::array<int, 2>> pairs, double stiffness,
                       std::vector<double> rest_lengths)
  : name_(std::move(name)), group_(group), pairs_(std::move(pairs)), k_(stiffness), rest_(std::move(rest_lengths)),
    table_(pairs_, {1, 0})
{
  if (!(stiffness >= 0)) throw InputError(name_ + ": spring stiffness " + std::to_string(stiffness) + " is negative");
  if (rest_.size() != pairs_.size()) throw InputError(name_ + ": one rest length per spring is required");
}

double SpringTerm::energy(const Box &box, const double *x) const
{
  double e = 0;
  for (std::size_t b = 0; b < pairs_.size(); ++b) {
    const double s = norm(box.delta(load(x, pairs_[b][0]), load(x, pairs_[b][1]))) - rest_[b];
    e += s * s;
  }
  return 0.5 * k_ * e;
}

double SpringTerm::energy_gradient(const Box &box, const double *x, double *g) const
{
  const double e = spring_pass(box, x, table_, rest_.data(), k_, scratch_, g); // energy/fiber_kernels.hpp
  return 0.5 * k_ * e;
}

void SpringTerm::coupled_nodes(std::vector<std::array<int, 2>> &pairs) const
{
  pairs.insert(pairs.end(), pairs_.begin(), pairs_.end());
}

void SpringTerm::add_hessian(const Box &box, const double *x, HessianSink &sink) const
{
  double kb[9], minus[9];
  for (std::size_t b = 0; b < pairs_.size(); ++b) {
    const int i = pairs_[b][0], j = pairs_[b][1];
    spring_block(k_, box.delta(load(x, i), load(x, j)), rest_[b], kb);
    for (int p = 0; p < 9; ++p) minus[p] = -kb[p]; // +K on the diagonal blocks, -K off them
    sink.add(i, i, kb);
    sink.add(j, j, kb);
    sink.add(i, j, minus);
    sink.add(j, i, minus);
  }
}

void SpringTerm::lengths(const Box &box, const double *x, double *out) const
{
  for (std::size_t b = 0; b < pairs_.size(); ++b) out[b] = length(box, x, b);
}

void SpringTerm::tension_sums(const Box &box, const double *x, double *sum_t, double *sum_tl) const
{
  double st = 0, stl = 0;
  for (std::size_t b = 0; b < pairs_.size(); ++b) {
    const double l = norm(box.delta(load(x, pairs_[b][0]), load(x, pairs_[b][1])));
    const double t = k_ * (l - rest_[b]);
    st += t;
    stl += t * l;
  }
  *sum_t = st;
  *sum_tl = stl;
}

} // namespace sf
