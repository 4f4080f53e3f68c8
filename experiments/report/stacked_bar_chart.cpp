#include "experiments/report/stacked_bar_chart.hpp"

#include <algorithm>
#include <numeric>

#include "experiments/report/axis_ticks.hpp"
#include "experiments/report/plot_legend.hpp"
#include "experiments/report/svg_canvas.hpp"

namespace gv2r::exp {
namespace {

constexpr double kLeft = 56, kRight = 16, kTop = 30, kBottom = 70, kSlot = 84;

int total(const StackedBar& bar) {
  return std::accumulate(bar.counts.begin(), bar.counts.end(), 0);
}

void draw_bar(SvgCanvas& svg, const StackedBarChart& chart, const StackedBar& bar, double cx,
              double bottom, double per_item) {
  const double w = 0.6 * kSlot;
  double y = bottom;
  const Stroke border{"#fff", 0.8};
  for (std::size_t c = 0; c < bar.counts.size() && c < chart.classes.size(); ++c) {
    if (bar.counts[c] <= 0) continue;
    const double h = bar.counts[c] * per_item;
    svg.rect(cx - 0.5 * w, y - h, w, h, chart.classes[c].colour, &border);
    if (h >= 13)
      svg.text(cx, y - 0.5 * h + 4, std::to_string(bar.counts[c]), 10, "middle",
               chart.classes[c].colour == "#000000" ? "#fff" : "#111");
    y -= h;
  }
  svg.text(cx, y - 5, "n=" + std::to_string(total(bar)), 10, "middle",
           total(bar) ? "#222" : "#888");
}

}  // namespace

std::string render_stacked_bar_chart(const StackedBarChart& chart) {
  const double width =
      std::max(560.0, kLeft + kRight + kSlot * static_cast<double>(chart.bars.size()));
  std::vector<LegendEntry> legend;
  for (const StackClass& c : chart.classes)
    legend.push_back({c.label, c.colour, false, LegendEntry::kBox});
  const int legend_rows = legend_row_count(legend, width - kLeft - kRight);
  const double height = chart.height + 16.0 * legend_rows;
  SvgCanvas svg(width, height, chart.id, chart.title);
  svg.rect(0, 0, width, height, "#fff");
  svg.text(8, 16, chart.title, 13, "start", "#111", true);
  int most = 1;
  for (const StackedBar& bar : chart.bars) most = std::max(most, total(bar));
  const AxisRange r = nice_range(0.0, most * 1.15, 5);
  const double left = kLeft, right = width - kRight, top = kTop, bottom = chart.height - kBottom;
  const double per_item = (bottom - top) / (r.hi - r.lo);
  for (double v : r.ticks) {
    const double y = bottom - (v - r.lo) * per_item;
    svg.line(left, y, right, y, Stroke{"#e3e3e3", 1.0});
    svg.text(left - 6, y + 4, tick_label(v, r.step), 11, "end", "#444");
  }
  svg.text(14, 0.5 * (top + bottom), chart.y_label, 12, "middle", "#222", false, -90);
  const double slot = chart.bars.empty() ? 0 : (right - left) / chart.bars.size();
  for (std::size_t i = 0; i < chart.bars.size(); ++i) {
    const double cx = left + (i + 0.5) * slot;
    draw_bar(svg, chart, chart.bars[i], cx, bottom, per_item);
    svg.text(cx, bottom + 14, chart.bars[i].label, 10, "middle", "#222");
    svg.text(cx, bottom + 26, chart.bars[i].sublabel, 10, "middle", "#555");
  }
  svg.line(left, bottom, right, bottom, Stroke{"#444", 1.0});
  svg.line(left, top, left, bottom, Stroke{"#444", 1.0});
  draw_legend(svg, legend, kLeft, chart.height - 8, width - kLeft - kRight);
  return svg.str();
}

}  // namespace gv2r::exp
