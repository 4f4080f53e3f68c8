#include "experiments/report/bar_chart.hpp"

#include <algorithm>
#include <cmath>

#include "experiments/report/axis_ticks.hpp"
#include "experiments/report/svg_canvas.hpp"

namespace gv2r::exp {
namespace {

constexpr double kLeft = 62, kRight = 20, kTop = 34, kBottom = 42;

AxisRange value_range(const BarChart& chart) {
  std::vector<double> values{0.0};
  for (const Bar& b : chart.bars) values.push_back(b.value);
  for (const ThresholdLine& t : chart.thresholds) values.push_back(t.y);
  auto [lo, hi] = finite_extent(values);
  if (chart.y_max) hi = *chart.y_max;
  return nice_range(std::min(lo, 0.0), hi, 5);
}

}  // namespace

std::string render_bar_chart(const BarChart& chart) {
  SvgCanvas svg(chart.width, chart.height, chart.id, chart.title);
  svg.rect(0, 0, chart.width, chart.height, "#fff");
  svg.text(8, 16, chart.title, 13, "start", "#111", true);
  const AxisRange r = value_range(chart);
  const double left = kLeft, right = chart.width - kRight, top = kTop,
               bottom = chart.height - kBottom;
  auto to_y = [&](double v) { return bottom - (v - r.lo) / (r.hi - r.lo) * (bottom - top); };
  for (double v : r.ticks) {
    svg.line(left, to_y(v), right, to_y(v), Stroke{"#e3e3e3", 1.0});
    svg.text(left - 6, to_y(v) + 4, tick_label(v, r.step), 11, "end", "#444");
  }
  svg.text(14, 0.5 * (top + bottom), chart.y_label, 12, "middle", "#222", false, -90);
  const double slot = chart.bars.empty() ? 0 : (right - left) / chart.bars.size();
  const double bar_w = std::min(60.0, 0.7 * slot);
  for (size_t i = 0; i < chart.bars.size(); ++i) {
    const Bar& b = chart.bars[i];
    const double cx = left + (i + 0.5) * slot;
    svg.text(cx, bottom + 16, b.label, 11, "middle", "#222");
    if (!std::isfinite(b.value)) {
      svg.text(cx, bottom - 6, "n/a", 11, "middle", "#888");
      continue;
    }
    const double y0 = to_y(0.0), y1 = to_y(b.value);
    if (std::fabs(y1 - y0) < 1.0) {  // zero: a visible marker on the axis, never nothing
      svg.line(cx - 0.5 * bar_w, y0 - 1.5, cx + 0.5 * bar_w, y0 - 1.5, Stroke{b.colour, 3.0});
    } else {
      svg.rect(cx - 0.5 * bar_w, std::min(y0, y1), bar_w, std::fabs(y1 - y0), b.colour);
    }
    svg.text(cx, std::min(y0, y1) - 5, svg_number(b.value, chart.decimals) + chart.unit, 11,
             "middle", "#222");
  }
  for (const ThresholdLine& t : chart.thresholds) {
    svg.line(left, to_y(t.y), right, to_y(t.y), Stroke{t.colour, 1.4, "6 4"});
    svg.text(right, to_y(t.y) - 4, t.label, 11, "end", t.colour);
  }
  svg.line(left, to_y(0.0), right, to_y(0.0), Stroke{"#444", 1.0});
  svg.line(left, top, left, bottom, Stroke{"#444", 1.0});
  return svg.str();
}

}  // namespace gv2r::exp
