#include "experiments/wilson_interval.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace gv2r::exp {

ProportionInterval wilson_interval(int successes, int trials, double z) {
  assert(successes >= 0 && successes <= trials);
  if (trials <= 0) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    return {nan, nan};
  }
  const double n = trials;
  const double p = successes / n;
  const double z2 = z * z;
  const double denominator = 1.0 + z2 / n;
  const double centre = (p + z2 / (2.0 * n)) / denominator;
  const double half = z / denominator * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n));
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

}  // namespace gv2r::exp
