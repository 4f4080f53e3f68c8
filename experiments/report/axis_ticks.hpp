#pragma once
// Axis ranges with "nice" tick values (1, 2, 5 x 10^k steps) for the report's plots.

#include <string>
#include <utility>
#include <vector>

namespace gv2r::exp {

struct AxisRange {
  double lo = 0.0;
  double hi = 1.0;
  double step = 0.1;
  std::vector<double> ticks;  ///< lo, lo + step, ..., hi
};

/// The smallest range of whole tick steps holding [lo, hi], with about `target_ticks` ticks.
/// Non-finite bounds are ignored; no finite bound gives [0, 1]; lo == hi widens to a unit
/// around the value (or [0, 1] at zero).
AxisRange nice_range(double lo, double hi, int target_ticks = 5);

/// A tick label: the value with as many decimals as the step needs ("0.25", "10", "-5").
std::string tick_label(double value, double step);

/// The finite minimum and maximum of `values` (NaN, NaN when none is finite).
std::pair<double, double> finite_extent(const std::vector<double>& values);

}  // namespace gv2r::exp
