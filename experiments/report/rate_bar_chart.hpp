#pragma once
// A grouped bar chart of success rates as inline SVG: one group per category (a task, a level),
// one bar per series (a variant, in its method's colour) with its 95 % confidence interval as
// an error bar and "successes/trials" and the rate written above it. A 0 % bar is a visible
// marker on the axis; a bar without trials is written "n/a" (never a zero). The y axis is
// 0..100 %; a legend names the series.

#include <string>
#include <vector>

namespace gv2r::exp {

struct RateBar {
  int successes = 0;
  int trials = 0;                ///< 0: no trial, no bar
  double low = 0.0, high = 0.0;  ///< the interval, fractions 0..1
};

struct RateSeries {
  std::string label;
  std::string colour;
  double opacity = 1.0;       ///< fill opacity (variants of one method share its colour)
  std::vector<RateBar> bars;  ///< one per group
};

struct RateBarChart {
  std::string id;
  std::string title;
  std::vector<std::string> groups;  ///< labels under the groups
  std::vector<RateSeries> series;
  double height = 320;  ///< the width follows from the number of bars (at least 560)
};

/// The width the chart takes.
double rate_bar_chart_width(const RateBarChart& chart);
std::string render_rate_bar_chart(const RateBarChart& chart);

}  // namespace gv2r::exp
