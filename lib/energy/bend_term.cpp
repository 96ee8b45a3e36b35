#include "energy/bend_term.hpp"

#include <cmath>

#include "core/error.hpp"

namespace sf {

BendTerm::BendTerm(std::vector<std::array<int, 3>> triplets, double stiffness)
  : triplets_(std::move(triplets)), k_(stiffness), table_(triplets_, {0, 2, 1})
{
  if (!(stiffness >= 0)) throw InputError("FiberBend: bending stiffness " + std::to_string(stiffness) + " is negative");
}

namespace {
// Arms a = x_i - x_j and b = x_k - x_j of one triplet, their lengths and cos(theta).
struct Arms {
  Vec3 a, b;
  double la, lb, c;
};
inline Arms arms(const Box &box, const double *x, const std::array<int, 3> &t)
{
  Arms r;
  const Vec3 xj = load(x, t[1]);
  r.a = box.delta(xj, load(x, t[0]));
  r.b = box.delta(xj, load(x, t[2]));
  r.la = norm(r.a);
  r.lb = norm(r.b);
  r.c = dot(r.a, r.b) / (r.la * r.lb);
  return r;
}
} // namespace

double BendTerm::energy(const Box &box, const double *x) const
{
  double e = 0;
  for (const auto &t : triplets_) {
    const double s = 1.0 + arms(box, x, t).c;
    e += s * s;
  }
  return 0.5 * k_ * e;
}

double BendTerm::energy_gradient(const Box &box, const double *x, double *g) const
{
  const double e = bend_pass(box, x, table_, k_, scratch_, g); // energy/fiber_kernels.hpp
  return 0.5 * k_ * e;
}

void BendTerm::coupled_nodes(std::vector<std::array<int, 2>> &pairs) const
{
  for (const auto &t : triplets_) {
    pairs.push_back({t[0], t[1]});
    pairs.push_back({t[1], t[2]});
    pairs.push_back({t[0], t[2]});
  }
}

void BendTerm::add_hessian(const Box &box, const double *x, HessianSink &sink) const
{
  double block[3][3][9]; // block[m][n]: nodes (i, j, k)[m] and [n]
  for (const auto &t : triplets_) {
    const Arms r = arms(box, x, t);
    const double ia = 1.0 / r.la, ib = 1.0 / r.lb, c = r.c, s = 1.0 + c;
    const Vec3 ua = ia * r.a, ub = ib * r.b;
    const Vec3 ga = ia * (ub - c * ua), gb = ib * (ua - c * ub); // dc/da, dc/db
    // Second derivatives of c with respect to the arms (derived in docs/design/energy.md):
    //   Caa = -(ua ga^T + ga ua^T)/la - c (I - ua ua^T)/la^2
    //   Cab = (I - ub ub^T)/(la lb) - ua gb^T / la
    for (int p = 0; p < 3; ++p)
      for (int q = 0; q < 3; ++q) {
        const double id = p == q ? 1.0 : 0.0;
        const double caa = -(ua[p] * ga[q] + ga[p] * ua[q]) * ia - c * (id - ua[p] * ua[q]) * ia * ia;
        const double cbb = -(ub[p] * gb[q] + gb[p] * ub[q]) * ib - c * (id - ub[p] * ub[q]) * ib * ib;
        const double cab = (id - ub[p] * ub[q]) * ia * ib - ua[p] * gb[q] * ia;
        const double cba = (id - ua[p] * ua[q]) * ia * ib - ub[p] * ga[q] * ib;
        const double aa = k_ * (ga[p] * ga[q] + s * caa), bb = k_ * (gb[p] * gb[q] + s * cbb);
        const double ab = k_ * (ga[p] * gb[q] + s * cab), ba = k_ * (gb[p] * ga[q] + s * cba);
        // x_i = x_j + a, x_k = x_j + b: da/dx = (1, -1, 0), db/dx = (0, -1, 1).
        const int e = 3 * p + q;
        block[0][0][e] = aa;
        block[0][2][e] = ab;
        block[2][0][e] = ba;
        block[2][2][e] = bb;
        block[0][1][e] = -(aa + ab);
        block[1][0][e] = -(aa + ba);
        block[2][1][e] = -(ba + bb);
        block[1][2][e] = -(ab + bb);
        block[1][1][e] = aa + ab + ba + bb;
      }
    for (int m = 0; m < 3; ++m)
      for (int n = 0; n < 3; ++n) sink.add(t[m], t[n], block[m][n]);
  }
}

} // namespace sf
