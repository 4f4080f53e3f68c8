#include "experiments/report/rate_bar_chart.hpp"

#include <algorithm>
#include <cmath>

#include "experiments/report/plot_legend.hpp"
#include "experiments/report/svg_canvas.hpp"

namespace gv2r::exp {
namespace {

constexpr double kLeft = 56, kRight = 16, kTop = 30, kBarSlot = 40, kGroupGap = 24;
constexpr double kAxisTop = 118;  // % at the top of the plot area: room for the labels of 100 %

struct Frame {
  double left, right, top, bottom;
  double to_y(double percent) const { return bottom - percent / kAxisTop * (bottom - top); }
};

double group_width(const RateBarChart& chart) {
  return static_cast<double>(std::max<std::size_t>(1, chart.series.size())) * kBarSlot;
}

void draw_axes(SvgCanvas& svg, const Frame& f) {
  for (int v = 0; v <= 100; v += 20) {
    svg.line(f.left, f.to_y(v), f.right, f.to_y(v), Stroke{"#e3e3e3", 1.0});
    svg.text(f.left - 6, f.to_y(v) + 4, std::to_string(v), 11, "end", "#444");
  }
  svg.text(14, 0.5 * (f.top + f.bottom), "Success rate (%)", 12, "middle", "#222", false, -90);
  svg.line(f.left, f.bottom, f.right, f.bottom, Stroke{"#444", 1.0});
  svg.line(f.left, f.top, f.left, f.bottom, Stroke{"#444", 1.0});
}

void draw_bar(SvgCanvas& svg, const Frame& f, double cx, const RateSeries& s, const RateBar& b) {
  const double w = 0.72 * kBarSlot;
  const std::string count = std::to_string(b.successes) + "/" + std::to_string(b.trials);
  if (b.trials <= 0) {
    svg.text(cx, f.bottom - 6, "n/a", 10, "middle", "#888");
    svg.text(cx, f.bottom - 18, count, 10, "middle", "#888");
    return;
  }
  const double rate = 100.0 * b.successes / b.trials;
  const double y0 = f.bottom, y1 = f.to_y(rate);
  const Stroke outline{s.colour, 1.0};
  if (y0 - y1 < 1.0) {  // 0 %: a visible marker on the axis, never nothing
    svg.line(cx - 0.5 * w, y0 - 1.5, cx + 0.5 * w, y0 - 1.5, Stroke{s.colour, 3.0});
  } else {
    svg.rect(cx - 0.5 * w, y1, w, y0 - y1, s.colour, s.opacity < 1.0 ? &outline : nullptr,
             s.opacity);
  }
  const double lo = f.to_y(100.0 * b.low), hi = f.to_y(100.0 * b.high);
  if (std::isfinite(lo) && std::isfinite(hi)) {
    const Stroke whisker{"#000", 1.2};
    svg.line(cx, lo, cx, hi, whisker);
    svg.line(cx - 5, lo, cx + 5, lo, whisker);
    svg.line(cx - 5, hi, cx + 5, hi, whisker);
  }
  const double label_y = std::min(y1, std::isfinite(hi) ? hi : y1) - 4;
  svg.text(cx, label_y, count, 10, "middle", "#222");
  svg.text(cx, label_y - 11, svg_number(rate, 0) + "%", 10, "middle", "#222", true);
}

std::vector<LegendEntry> legend_of(const RateBarChart& chart) {
  std::vector<LegendEntry> entries;
  for (const RateSeries& s : chart.series) {
    LegendEntry e{s.label, s.colour, false, LegendEntry::kBox};
    e.opacity = s.opacity;
    entries.push_back(e);
  }
  return entries;
}

}  // namespace

double rate_bar_chart_width(const RateBarChart& chart) {
  const double groups = static_cast<double>(std::max<std::size_t>(1, chart.groups.size()));
  return std::max(560.0, kLeft + kRight + groups * (group_width(chart) + kGroupGap));
}

std::string render_rate_bar_chart(const RateBarChart& chart) {
  const double width = rate_bar_chart_width(chart);
  const std::vector<LegendEntry> legend = legend_of(chart);
  const int legend_rows = legend_row_count(legend, width - kLeft - kRight);
  const double height = chart.height + 16.0 * legend_rows;
  SvgCanvas svg(width, height, chart.id, chart.title);
  svg.rect(0, 0, width, height, "#fff");
  svg.text(8, 16, chart.title, 13, "start", "#111", true);
  const Frame f{kLeft, width - kRight, kTop, chart.height - 40};
  draw_axes(svg, f);
  const double slot = (f.right - f.left) / std::max<std::size_t>(1, chart.groups.size());
  for (std::size_t g = 0; g < chart.groups.size(); ++g) {
    const double centre = f.left + (g + 0.5) * slot;
    svg.text(centre, f.bottom + 16, chart.groups[g], 11, "middle", "#222");
    const double first = centre - 0.5 * group_width(chart) + 0.5 * kBarSlot;
    for (std::size_t s = 0; s < chart.series.size(); ++s)
      if (g < chart.series[s].bars.size())
        draw_bar(svg, f, first + s * kBarSlot, chart.series[s], chart.series[s].bars[g]);
  }
  draw_legend(svg, legend, kLeft, chart.height - 8, width - kLeft - kRight);
  return svg.str();
}

}  // namespace gv2r::exp
