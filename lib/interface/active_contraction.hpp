#pragma once
// Active shortening of linker rest lengths (paper, Eq. "active_linker_update"): at every
// update, l0 <- l_aim + q (l0 - l_aim) for each linker whose rest length is still above
// l_aim + stop_tolerance and whose current length l is within pause_stretch of l0 (a linker
// stretched further pauses; it is not removed). One rule for every kind of linker: the
// contraction sees linkers only through RestLengths.
#include <cstddef>

#include "core/box.hpp"

namespace sf {

class SpringTerm;

struct ContractionRule {
  double aim = 0.2;             // l_aim = l_L0^tar
  double q = 0.99;              // geometric factor per update, in (0, 1)
  double stop_tolerance = 1e-3; // shortening ends once l0 <= l_aim + stop_tolerance
  double pause_stretch = 0.2;   // shortening pauses while |l - l0| > pause_stretch
};

// What the contraction needs of a set of linkers: their number, current lengths and rest lengths.
class RestLengths {
public:
  virtual ~RestLengths() = default;
  virtual std::size_t count() const = 0;
  virtual double length(const Box &box, const double *x, std::size_t i) const = 0;
  virtual double rest_length(std::size_t i) const = 0;
  virtual void set_rest_length(std::size_t i, double rest) = 0;
};

// The first `count` springs of a SpringTerm as linkers (the toy control's and the tests').
class SpringRestLengths final : public RestLengths {
public:
  explicit SpringRestLengths(SpringTerm &springs);
  SpringRestLengths(SpringTerm &springs, std::size_t count) : springs_(springs), count_(count) {}
  std::size_t count() const override { return count_; }
  double length(const Box &box, const double *x, std::size_t i) const override;
  double rest_length(std::size_t i) const override;
  void set_rest_length(std::size_t i, double rest) override;

private:
  SpringTerm &springs_;
  std::size_t count_;
};

// One update at positions x; returns how many rest lengths were shortened.
std::size_t contract(const ContractionRule &rule, const Box &box, const double *x, RestLengths &linkers);

// Whether every rest length has reached l_aim + stop_tolerance (paused ones may resume).
bool contraction_finished(const ContractionRule &rule, const RestLengths &linkers);

} // namespace sf
