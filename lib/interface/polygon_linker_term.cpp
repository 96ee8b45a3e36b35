#include "interface/polygon_linker_term.hpp"

#include <cmath>

#include "core/error.hpp"
#include "energy/spring_term.hpp"

namespace sf {

PolygonLinkerTerm::PolygonLinkerTerm(double stiffness) : k_(stiffness)
{
  if (!(stiffness >= 0)) throw InputError("linker stiffness K_LS = " + std::to_string(stiffness) + " is negative");
}

Vec3 PolygonLinkerTerm::separation(const Box &box, const double *x, const PolygonLinker &l) const
{
  const Vec3 first = load(x, l.vertices[0]);
  Vec3 mean;
  for (int v : l.vertices) mean += box.delta(first, load(x, v));
  return box.delta(load(x, l.fiber_node), first) + (1.0 / l.vertices.size()) * mean;
}

double PolygonLinkerTerm::length(const Box &box, const double *x, int index) const
{
  return norm(separation(box, x, linkers_[index]));
}

int PolygonLinkerTerm::add(const Box &box, const double *x, int fiber_node, int polygon, std::vector<int> vertices)
{
  if (vertices.size() < 3) throw InputError("a linker needs a polygon of at least 3 vertices");
  linkers_.push_back({fiber_node, polygon, std::move(vertices), 0.0});
  linkers_.back().rest_length = length(box, x, static_cast<int>(linkers_.size()) - 1);
  return static_cast<int>(linkers_.size()) - 1;
}

void PolygonLinkerTerm::remove(int index)
{
  linkers_[index] = std::move(linkers_.back());
  linkers_.pop_back();
}

double PolygonLinkerTerm::energy(const Box &box, const double *x) const
{
  double e = 0;
  for (const auto &l : linkers_) {
    const double s = norm(separation(box, x, l)) - l.rest_length;
    e += s * s;
  }
  return 0.5 * k_ * e;
}

double PolygonLinkerTerm::energy_gradient(const Box &box, const double *x, double *g) const
{
  double e = 0;
  for (const auto &l : linkers_) {
    const Vec3 d = separation(box, x, l);
    const double len = norm(d), s = len - l.rest_length;
    e += s * s;
    const Vec3 f = (k_ * s / len) * d; // dE/d(centroid) = -dE/d(fiber node)
    add_to(g, l.fiber_node, -f);
    const Vec3 share = (1.0 / l.vertices.size()) * f;
    for (int v : l.vertices) add_to(g, v, share);
  }
  return 0.5 * k_ * e;
}

void PolygonLinkerTerm::coupled_nodes(std::vector<std::array<int, 2>> &pairs) const
{
  for (const auto &l : linkers_)
    for (std::size_t a = 0; a < l.vertices.size(); ++a) {
      pairs.push_back({l.fiber_node, l.vertices[a]});
      for (std::size_t b = a + 1; b < l.vertices.size(); ++b) pairs.push_back({l.vertices[a], l.vertices[b]});
    }
}

void PolygonLinkerTerm::add_hessian(const Box &box, const double *x, HessianSink &sink) const
{
  // With d = c - r and K = k [u u^T + (1 - l0/l)(I - u u^T)] = d^2E/dd^2: H_rr = K,
  // H_rv = -K/n, H_vw = K/n^2 (c is the mean of n vertices).
  double kb[9], fv[9], vv[9];
  for (const auto &l : linkers_) {
    const Vec3 d = separation(box, x, l);
    spring_block(k_, d, l.rest_length, kb);
    const double n = static_cast<double>(l.vertices.size());
    for (int p = 0; p < 9; ++p) {
      fv[p] = -kb[p] / n;
      vv[p] = kb[p] / (n * n);
    }
    sink.add(l.fiber_node, l.fiber_node, kb);
    for (int v : l.vertices) {
      sink.add(l.fiber_node, v, fv);
      sink.add(v, l.fiber_node, fv);
      for (int w : l.vertices) sink.add(v, w, vv);
    }
  }
}

} // namespace sf
