#pragma once
// A bar chart as inline SVG: one bar per category with its value written above it, optional
// threshold lines. A bar of value 0 is drawn as a visible zero-height marker (a short thick
// line on the axis) so that "zero" is never mistaken for "missing"; a NaN value is drawn as
// "n/a" with no bar.

#include <optional>
#include <string>
#include <vector>

#include "experiments/report/line_plot.hpp"

namespace gv2r::exp {

struct Bar {
  std::string label;
  double value = 0.0;
  std::string colour = "#1f77b4";
};

struct BarChart {
  std::string id;
  std::string title;
  std::string y_label;
  std::string unit;  ///< appended to the value labels ("%", " s")
  int decimals = 2;  ///< of the value labels
  double width = 560, height = 260;
  std::vector<Bar> bars;
  std::vector<ThresholdLine> thresholds;
  std::optional<double> y_max;  ///< fixed upper bound (e.g. 100 for percentages)
};

std::string render_bar_chart(const BarChart& chart);

}  // namespace gv2r::exp
