#include "experiments/report/line_plot.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>

#include "experiments/report/axis_ticks.hpp"
#include "experiments/report/plot_legend.hpp"
#include "experiments/report/svg_canvas.hpp"

namespace gv2r::exp {
namespace {

constexpr double kLeft = 62, kRightMargin = 86, kTitleHeight = 22, kBottomMargin = 44,
                 kMarkerBand = 12;

std::vector<LegendEntry> legend_entries(const LinePlot& plot) {
  std::vector<LegendEntry> entries;
  for (const LineSeries& s : plot.series)
    if (!s.name.empty()) entries.push_back({s.name, s.colour, s.dashed, LegendEntry::kLine});
  for (const ThresholdLine& t : plot.thresholds)
    if (!t.label.empty()) entries.push_back({t.label, t.colour, true, LegendEntry::kLine});
  std::set<std::string> seen;
  for (const XMarker& m : plot.markers)
    if (!m.label.empty() && seen.insert(m.label).second)
      entries.push_back({m.label, m.colour, false, LegendEntry::kTriangle});
  return entries;
}

void draw_axes(SvgCanvas& svg, const LinePlot& plot, const PlotFrame& f, const AxisRange& xr,
               const AxisRange& yr) {
  const Stroke grid{"#e3e3e3", 1.0};
  const Stroke axis{"#444", 1.0};
  for (double v : yr.ticks) {
    const double y = f.to_y(v);
    svg.line(f.left, y, f.right, y, grid);
    svg.text(f.left - 6, y + 4, tick_label(v, yr.step), 11, "end", "#444");
  }
  const double label_y = f.bottom + (plot.markers.empty() ? 15 : 15 + kMarkerBand);
  for (double v : xr.ticks) {
    const double x = f.to_x(v);
    svg.line(x, f.top, x, f.bottom, grid);
    svg.line(x, f.bottom, x, f.bottom + 4, axis);
    svg.text(x, label_y, tick_label(v, xr.step), 11, "middle", "#444");
  }
  svg.line(f.left, f.bottom, f.right, f.bottom, axis);
  svg.line(f.left, f.top, f.left, f.bottom, axis);
  svg.text(0.5 * (f.left + f.right), plot.height - 6, plot.x_label, 12, "middle", "#222");
  svg.text(14, 0.5 * (f.top + f.bottom), plot.y_label, 12, "middle", "#222", false, -90);
}

// The series as polylines broken at non-finite samples; lone samples as dots.
void draw_series(SvgCanvas& svg, const LineSeries& s, const PlotFrame& f) {
  const Stroke stroke{s.colour, s.width, s.dashed ? "5 3" : ""};
  std::vector<std::pair<double, double>> run;
  auto flush = [&] {
    if (run.size() == 1) svg.circle(run[0].first, run[0].second, 2.2, s.colour);
    svg.polyline(run, stroke);
    run.clear();
  };
  const size_t n = std::min(s.x.size(), s.y.size());
  for (size_t i = 0; i < n; ++i) {
    if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {
      flush();
      continue;
    }
    const double y = std::clamp(f.to_y(s.y[i]), f.top, f.bottom);
    run.emplace_back(f.to_x(s.x[i]), y);
    if (s.dots) svg.circle(run.back().first, y, 1.8, s.colour);
  }
  flush();
}

void draw_thresholds_and_markers(SvgCanvas& svg, const LinePlot& plot, const PlotFrame& f) {
  for (const ThresholdLine& t : plot.thresholds) {
    const double y = f.to_y(t.y);
    if (y < f.top - 0.5 || y > f.bottom + 0.5) continue;
    svg.line(f.left, y, f.right, y, Stroke{t.colour, 1.4, "6 4"});
    svg.text(f.right + 4, y + 4, svg_number(t.y, 2), 11, "start", t.colour);
  }
  for (const XMarker& m : plot.markers) {
    const double x = f.to_x(m.x);
    if (x < f.left - 0.5 || x > f.right + 0.5) continue;
    const double y = f.bottom + 3;
    svg.raw("<path d=\"M" + svg_number(x) + " " + svg_number(y) + " l-4 8 h8 z\" fill=\"" +
            escape_xml(m.colour) + "\"/>\n");
  }
}

}  // namespace

PlotFrame line_plot_frame(const LinePlot& plot) {
  std::vector<double> xs, ys;
  for (const LineSeries& s : plot.series) {
    xs.insert(xs.end(), s.x.begin(), s.x.end());
    for (size_t i = 0; i < s.y.size() && i < s.x.size(); ++i)
      if (std::isfinite(s.x[i])) ys.push_back(s.y[i]);
  }
  for (const ThresholdLine& t : plot.thresholds) ys.push_back(t.y);
  for (const XMarker& m : plot.markers) xs.push_back(m.x);
  auto [x_lo, x_hi] = finite_extent(xs);
  auto [y_lo, y_hi] = finite_extent(ys);
  if (plot.x_min) x_lo = *plot.x_min;
  if (plot.x_max) x_hi = *plot.x_max;
  if (plot.y_min) y_lo = *plot.y_min;
  if (plot.y_max) y_hi = *plot.y_max;
  const AxisRange xr = nice_range(x_lo, x_hi, 8);
  const AxisRange yr = nice_range(y_lo, y_hi, 5);
  const int legend_rows = legend_row_count(legend_entries(plot), plot.width - kLeft);
  PlotFrame f;
  f.left = kLeft;
  f.right = plot.width - kRightMargin;
  f.top = kTitleHeight + 8 + 16 * legend_rows;
  f.bottom = plot.height - kBottomMargin - (plot.markers.empty() ? 0 : kMarkerBand);
  f.x_lo = plot.x_min ? *plot.x_min : xr.lo;
  f.x_hi = plot.x_max ? *plot.x_max : xr.hi;
  f.y_lo = plot.y_min ? *plot.y_min : yr.lo;
  f.y_hi = plot.y_max ? *plot.y_max : yr.hi;
  if (f.x_hi <= f.x_lo) f.x_hi = f.x_lo + 1;
  if (f.y_hi <= f.y_lo) f.y_hi = f.y_lo + 1;
  return f;
}

std::string render_line_plot(const LinePlot& plot) {
  SvgCanvas svg(plot.width, plot.height, plot.id, plot.title);
  svg.rect(0, 0, plot.width, plot.height, "#fff");
  const PlotFrame f = line_plot_frame(plot);
  AxisRange xr = nice_range(f.x_lo, f.x_hi, 8);
  AxisRange yr = nice_range(f.y_lo, f.y_hi, 5);
  auto inside = [](AxisRange& r, double lo, double hi) {
    std::vector<double> kept;
    for (double v : r.ticks)
      if (v >= lo - 1e-9 * (hi - lo) && v <= hi + 1e-9 * (hi - lo)) kept.push_back(v);
    r.ticks = kept;
  };
  inside(xr, f.x_lo, f.x_hi);
  inside(yr, f.y_lo, f.y_hi);
  svg.text(8, 16, plot.title, 13, "start", "#111", true);
  draw_legend(svg, legend_entries(plot), kLeft, kTitleHeight + 10, plot.width - kLeft);
  draw_axes(svg, plot, f, xr, yr);
  draw_thresholds_and_markers(svg, plot, f);
  for (const LineSeries& s : plot.series) draw_series(svg, s, f);
  return svg.str();
}

}  // namespace gv2r::exp
