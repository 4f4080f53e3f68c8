#pragma once
// The Wilson score interval of a binomial proportion (used for every success rate).

namespace gv2r::exp {

/// z of a two-sided 95 % normal interval.
inline constexpr double kZ95 = 1.959963984540054;

struct ProportionInterval {
  double low = 0.0;   // fraction, 0..1
  double high = 0.0;  // fraction, 0..1
};

/// Wilson score interval for `successes` of `trials`:
///   centre = (p + z^2/2n) / (1 + z^2/n),  half = z / (1 + z^2/n) * sqrt(p(1-p)/n + z^2/4n^2).
/// Both bounds are NaN when trials == 0. Requires 0 <= successes <= trials.
ProportionInterval wilson_interval(int successes, int trials, double z = kZ95);

}  // namespace gv2r::exp
