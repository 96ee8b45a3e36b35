#pragma once
// Apparent shear modulus G(gamma) = dE_FB/dgamma / (V_norm gamma), with the derivative taken
// exactly as numpy.gradient does (second-order centred inside, first-order one-sided ends).
#include <vector>

namespace sf {

// numpy.gradient(y, x) with edge_order = 1 (non-uniform spacing allowed).
std::vector<double> numpy_gradient(const std::vector<double> &y, const std::vector<double> &x);

// G at every recorded strain; NaN where gamma = 0 (undefined) or with fewer than two points.
std::vector<double> apparent_modulus(const std::vector<double> &gamma, const std::vector<double> &e_fb, double v_norm);

} // namespace sf
