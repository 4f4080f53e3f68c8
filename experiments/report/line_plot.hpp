#pragma once
// A line plot as inline SVG: axes with nice ticks, labelled axes, a legend, series whose NaN
// samples break the line (a gap, never a zero), horizontal threshold lines and markers at
// given x positions (e.g. invalid frames) in a band under the plot area.

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace gv2r::exp {

struct LineSeries {
  LineSeries(std::string name_ = "", std::string colour_ = "#1f77b4", std::vector<double> x_ = {},
             std::vector<double> y_ = {})
      : name(std::move(name_)), colour(std::move(colour_)), x(std::move(x_)), y(std::move(y_)) {}
  std::string name;  ///< legend entry
  std::string colour;
  std::vector<double> x, y;  ///< same length; a non-finite y is a gap
  bool dashed = false;
  bool dots = false;  ///< a dot at every finite sample (isolated samples always get one)
  double width = 1.6;
};

struct ThresholdLine {
  double y = 0.0;
  std::string label;  ///< written at the line's right end
  std::string colour = "#d62728";
};

/// A mark at x in the band under the plot area (a small triangle), with a legend entry per
/// distinct label.
struct XMarker {
  double x = 0.0;
  std::string label;
  std::string colour = "#d62728";
};

struct LinePlot {
  std::string id;  ///< the <svg> element's id
  std::string title;
  std::string x_label, y_label;
  double width = 560, height = 280;
  std::vector<LineSeries> series;
  std::vector<ThresholdLine> thresholds;
  std::vector<XMarker> markers;
  std::optional<double> y_min, y_max;  ///< fixed bounds (else from the data and thresholds)
  std::optional<double> x_min, x_max;
};

/// The plot's geometry, exposed for tests: data -> SVG coordinates.
struct PlotFrame {
  double left, top, right, bottom;  ///< plot area in SVG units
  double x_lo, x_hi, y_lo, y_hi;    ///< axis ranges
  double to_x(double x) const { return left + (x - x_lo) / (x_hi - x_lo) * (right - left); }
  double to_y(double y) const { return bottom - (y - y_lo) / (y_hi - y_lo) * (bottom - top); }
};

/// The axis ranges the plot will use (nice ranges over the finite data, thresholds, bounds).
PlotFrame line_plot_frame(const LinePlot& plot);

/// The whole <svg> element.
std::string render_line_plot(const LinePlot& plot);

}  // namespace gv2r::exp
