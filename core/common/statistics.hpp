#pragma once
// The median of a sample, with the rule for an even count stated at every call.
//
// For n values sorted ascending as v[0] <= ... <= v[n-1], the median is v[n/2] when n is odd.
// When n is even there are two middle values, v[n/2 - 1] and v[n/2], and the caller names which
// median it means (EvenMedian):
//  - upper: v[n/2], always one of the values (a pixel coordinate, a measured depth);
//  - mean:  (v[n/2 - 1] + v[n/2]) / 2, formed in double.
// The result is a double; for float values it is exact under `upper` (a float converts to double
// without rounding), so a caller working in float gets its value back with static_cast<float>.
// NaN has no place in an order and is not allowed in the values.

#include <algorithm>
#include <stdexcept>
#include <vector>

namespace gv2r::core {

enum class EvenMedian {
  upper,  ///< the upper of the two middle values, v[n/2]
  mean,   ///< the mean of the two middle values
};

/// The median of `values` (taken by copy and reordered inside; the caller's order is kept) under
/// `even`'s rule for an even count. Throws std::invalid_argument when `values` is empty.
template <typename T>
double median(std::vector<T> values, EvenMedian even) {
  if (values.empty()) throw std::invalid_argument("median: no values");
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  const double upper = static_cast<double>(*middle);
  if (values.size() % 2 != 0 || even == EvenMedian::upper) return upper;
  const double lower = static_cast<double>(*std::max_element(values.begin(), middle));
  return 0.5 * (upper + lower);
}

}  // namespace gv2r::core
