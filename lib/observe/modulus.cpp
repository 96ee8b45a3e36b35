#include "observe/modulus.hpp"

#include <cmath>
#include <limits>

namespace sf {

std::vector<double> numpy_gradient(const std::vector<double> &y, const std::vector<double> &x)
{
  const std::size_t n = y.size();
  std::vector<double> d(n, std::numeric_limits<double>::quiet_NaN());
  if (n < 2 || x.size() != n) return d;
  d[0] = (y[1] - y[0]) / (x[1] - x[0]);
  d[n - 1] = (y[n - 1] - y[n - 2]) / (x[n - 1] - x[n - 2]);
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double hl = x[i] - x[i - 1], hr = x[i + 1] - x[i];
    d[i] = (hl * hl * y[i + 1] - hr * hr * y[i - 1] + (hr * hr - hl * hl) * y[i]) / (hl * hr * (hl + hr));
  }
  return d;
}

std::vector<double> apparent_modulus(const std::vector<double> &gamma, const std::vector<double> &e_fb, double v_norm)
{
  std::vector<double> g = numpy_gradient(e_fb, gamma);
  for (std::size_t i = 0; i < g.size(); ++i)
    g[i] = gamma[i] > 0 ? g[i] / (v_norm * gamma[i]) : std::numeric_limits<double>::quiet_NaN();
  return g;
}

} // namespace sf
