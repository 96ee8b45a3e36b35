#include "energy/bend_term.hpp"

#include "core/error.hpp"

namespace sf {

BendTerm::BendTerm(std::vector<std::array<int, 3>> triplets, double stiffness) : triplets_(std::move(triplets)), k_(stiffness)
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
  double e = 0;
  for (const auto &t : triplets_) {
    const Arms r = arms(box, x, t);
    const double s = 1.0 + r.c;
    e += s * s;
    // dc/da = (b/lb - c a/la) / la, dc/db = (a/la - c b/lb) / lb
    const double ia = 1.0 / r.la, ib = 1.0 / r.lb;
    const Vec3 ua = ia * r.a, ub = ib * r.b;
    const Vec3 ga = (k_ * s * ia) * (ub - r.c * ua);
    const Vec3 gb = (k_ * s * ib) * (ua - r.c * ub);
    add_to(g, t[0], ga);
    add_to(g, t[2], gb);
    add_to(g, t[1], -(ga + gb));
  }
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

PetscErrorCode BendTerm::add_hessian(const Box &box, const double *x, const int *dof, Mat H) const
{
  PetscFunctionBeginUser;
  double block[81];
  for (const auto &t : triplets_) {
    const PetscInt rows[3] = {dof[t[0]], dof[t[1]], dof[t[2]]};
    if (rows[0] < 0 && rows[1] < 0 && rows[2] < 0) continue;
    const Arms r = arms(box, x, t);
    const double ia = 1.0 / r.la, ib = 1.0 / r.lb, c = r.c, s = 1.0 + c;
    const Vec3 ua = ia * r.a, ub = ib * r.b;
    const Vec3 ga = ia * (ub - c * ua), gb = ib * (ua - c * ub); // dc/da, dc/db
    // Second derivatives of c with respect to the arms (derived in docs/energy.md):
    //   Caa = -(ua ga^T + ga ua^T)/la - c (I - ua ua^T)/la^2
    //   Cab = (I - ub ub^T)/(la lb) - ua gb^T / la
    double haa[3][3], hab[3][3], hbb[3][3];
    for (int p = 0; p < 3; ++p)
      for (int q = 0; q < 3; ++q) {
        const double id = p == q ? 1.0 : 0.0;
        const double caa = -(ua[p] * ga[q] + ga[p] * ua[q]) * ia - c * (id - ua[p] * ua[q]) * ia * ia;
        const double cbb = -(ub[p] * gb[q] + gb[p] * ub[q]) * ib - c * (id - ub[p] * ub[q]) * ib * ib;
        const double cab = (id - ub[p] * ub[q]) * ia * ib - ua[p] * gb[q] * ia;
        haa[p][q] = k_ * (ga[p] * ga[q] + s * caa);
        hbb[p][q] = k_ * (gb[p] * gb[q] + s * cbb);
        hab[p][q] = k_ * (ga[p] * gb[q] + s * cab);
      }
    // Nodes (i, j, k) with x_i = x_j + a, x_k = x_j + b: chain rule da/dx = (1, -1, 0), db/dx = (0, -1, 1).
    for (int p = 0; p < 3; ++p)
      for (int q = 0; q < 3; ++q) {
        const double aa = haa[p][q], bb = hbb[p][q], ab = hab[p][q], ba = hab[q][p];
        block[(0 + p) * 9 + 0 + q] = aa;
        block[(0 + p) * 9 + 6 + q] = ab;
        block[(6 + p) * 9 + 0 + q] = ba;
        block[(6 + p) * 9 + 6 + q] = bb;
        block[(0 + p) * 9 + 3 + q] = -(aa + ab);
        block[(3 + p) * 9 + 0 + q] = -(aa + ba);
        block[(6 + p) * 9 + 3 + q] = -(ba + bb);
        block[(3 + p) * 9 + 6 + q] = -(ab + bb);
        block[(3 + p) * 9 + 3 + q] = aa + ab + ba + bb;
      }
    PetscCall(MatSetValuesBlocked(H, 3, rows, 3, rows, block, ADD_VALUES));
  }
  PetscFunctionReturn(0);
}

} // namespace sf
