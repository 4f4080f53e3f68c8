#include "experiments/report/axis_ticks.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "experiments/report/svg_canvas.hpp"

namespace gv2r::exp {

AxisRange nice_range(double lo, double hi, int target_ticks) {
  if (!std::isfinite(lo) && !std::isfinite(hi)) lo = 0.0, hi = 1.0;
  if (!std::isfinite(lo)) lo = hi;
  if (!std::isfinite(hi)) hi = lo;
  if (lo > hi) std::swap(lo, hi);
  if (hi - lo <= 1e-12 * std::max(1.0, std::fabs(lo))) {
    // A constant: from zero to twice the value (a unit range at zero).
    if (lo == 0.0)
      hi = 1.0;
    else if (lo > 0.0)
      lo = 0.0, hi *= 2.0;
    else
      hi = 0.0, lo *= 2.0;
  }
  const int n = std::max(2, target_ticks);
  const double raw = (hi - lo) / (n - 1);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double step = magnitude;
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    step = m * magnitude;
    if (step >= raw) break;
  }
  AxisRange r;
  r.step = step;
  r.lo = std::floor(lo / step + 1e-9) * step;
  r.hi = std::ceil(hi / step - 1e-9) * step;
  if (r.hi <= r.lo) r.hi = r.lo + step;
  for (double v = r.lo; v <= r.hi + 0.5 * step; v += step)
    r.ticks.push_back(std::fabs(v) < 1e-12 * step ? 0.0 : v);
  return r;
}

std::string tick_label(double value, double step) {
  int decimals = 0;
  if (step > 0 && step < 1.0) decimals = static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
  const double scaled = step * std::pow(10.0, decimals);
  if (step > 0 && std::fabs(scaled - std::round(scaled)) > 1e-6) ++decimals;  // 2.5 x 10^k
  return svg_number(value, std::min(decimals, 6));
}

std::pair<double, double> finite_extent(const std::vector<double>& values) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (double v : values)
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  if (lo > hi) return {std::nan(""), std::nan("")};
  return {lo, hi};
}

}  // namespace gv2r::exp
