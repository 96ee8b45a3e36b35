#pragma once
// How one relaxation is stopped and checked: the solver layer's own settings (the scene layer
// fills them from the options).

namespace sf {

// energy: the paper's E_FB test; gradient: TAO's -tao_gatol; force: the toy control's
// sum of squared forces below force_sq_atol after more than min_iterations iterations.
enum class Criterion { Energy, Gradient, Force };

struct RelaxSpec {
  Criterion criterion = Criterion::Energy;
  int check_interval = 1000;  // paper: E_FB criterion assessed every 1000 iterations
  double energy_atol = 1e-5;  // |dE_FB| < atol
  double energy_rtol = 1e-3;  // or |dE_FB| / |E_FB_prev| < rtol
  double hessian_shift = 0;   // mu added to the Hessian diagonal (second-order solvers)
  bool polish = false;        // run a second solver (-polish_tao_*) after the first
  double force_sq_atol = 1e-10; // force criterion: sum of squared forces below this
  int min_iterations = 0;     // no criterion is tested before this many iterations
  bool certify = false;       // after each solve, bound lambda_min of the Hessian (a minimum?)
  // The default of FIRE's -tao_fire_local_power (per-node power test, docs/design/fire.md): a scene
  // file can set it without making the option unused under another solver.
  bool fire_local_power = false;
};

} // namespace sf
