// The report's SVG plotting helpers: nice axis ranges, gaps for missing samples, visible
// zero bars, success rates with their intervals and counts, stacked counts, escaping, base64 and
// non-overlapping labels.

#include <gtest/gtest.h>

#include <cmath>
#include <regex>
#include <string>

#include "experiments/report/axis_ticks.hpp"
#include "experiments/report/bar_chart.hpp"
#include "experiments/report/label_placement.hpp"
#include "experiments/report/line_plot.hpp"
#include "experiments/report/png_data_uri.hpp"
#include "experiments/report/rate_bar_chart.hpp"
#include "experiments/report/stacked_bar_chart.hpp"
#include "experiments/report/svg_canvas.hpp"
#include "experiments/wilson_interval.hpp"

namespace gv2r::exp {
namespace {

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(ReportSvg, NiceRangeHoldsTheDataInWholeSteps) {
  const AxisRange r = nice_range(0.3, 9.7, 5);
  EXPECT_DOUBLE_EQ(r.lo, 0.0);
  EXPECT_DOUBLE_EQ(r.hi, 10.0);
  EXPECT_DOUBLE_EQ(r.step, 2.5);
  ASSERT_EQ(r.ticks.size(), 5u);
  EXPECT_DOUBLE_EQ(r.ticks[1], 2.5);
  EXPECT_EQ(tick_label(2.5, r.step), "2.5");
  const AxisRange negative = nice_range(-0.013, 0.052, 5);
  EXPECT_LE(negative.lo, -0.013);
  EXPECT_GE(negative.hi, 0.052);
  EXPECT_LT(negative.hi - negative.lo, 0.2);
  // No finite data: the unit range; a constant: zero to twice it.
  const AxisRange none = nice_range(std::nan(""), std::nan(""));
  EXPECT_DOUBLE_EQ(none.lo, 0.0);
  EXPECT_DOUBLE_EQ(none.hi, 1.0);
  const AxisRange constant = nice_range(12, 12);
  EXPECT_DOUBLE_EQ(constant.lo, 0.0);
  EXPECT_GE(constant.hi, 24.0);
}

LinePlot error_like_plot(std::vector<double> y) {
  LinePlot p;
  p.id = "fig-test";
  p.title = "e <per> frame & more";
  p.x_label = "t";
  p.y_label = "px";
  LineSeries s{"e", "#123456"};
  for (size_t i = 0; i < y.size(); ++i) s.x.push_back(static_cast<double>(i));
  s.y = std::move(y);
  p.series.push_back(s);
  return p;
}

TEST(ReportSvg, AxisRangesCoverDataAndThresholds) {
  LinePlot p = error_like_plot({0.5, 4.2, 1.0, 2.0});
  p.thresholds.push_back({12.0, "eps_max", "#d00"});
  const PlotFrame f = line_plot_frame(p);
  EXPECT_LE(f.y_lo, 0.5);
  EXPECT_GE(f.y_hi, 12.0);
  EXPECT_LE(f.y_hi, 15.0);
  EXPECT_DOUBLE_EQ(f.x_lo, 0.0);
  EXPECT_GE(f.x_hi, 3.0);
  EXPECT_LT(f.to_y(12.0), f.to_y(0.5));  // up is smaller y in SVG
  EXPECT_NEAR(f.to_x(f.x_lo), f.left, 1e-9);
  const std::string svg = render_line_plot(p);
  EXPECT_NE(svg.find("id=\"fig-test\""), std::string::npos);
  EXPECT_NE(svg.find("e &lt;per&gt; frame &amp; more"), std::string::npos);
  EXPECT_EQ(svg.find("e <per>"), std::string::npos);
  EXPECT_NE(svg.find(">eps_max<"), std::string::npos);  // in the legend
}

TEST(ReportSvg, NanSampleIsAGapNotAZero) {
  const LinePlot p = error_like_plot({1.0, 2.0, std::nan(""), 3.0, 4.0, std::nan(""), 2.0});
  const PlotFrame f = line_plot_frame(p);
  const std::string svg = render_line_plot(p);
  // Two runs of two samples become two polylines; the lone last sample a dot.
  EXPECT_EQ(count(svg, "<polyline"), 2) << svg;
  EXPECT_EQ(count(svg, "<circle"), 1) << svg;
  // No polyline point sits at y = 0 (where a NaN drawn as zero would be).
  const std::string zero_y = "," + svg_number(f.to_y(0.0));
  std::smatch m;
  const std::regex points("points=\"([^\"]*)\"");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), points); it != std::sregex_iterator();
       ++it) {
    const std::string list = (*it)[1];
    EXPECT_EQ(list.find(zero_y), std::string::npos) << list;
    EXPECT_EQ(count(list, ","), 2) << list;
  }
}

TEST(ReportSvg, MarkersAreDrawnUnderTheAxisWithALegendEntry) {
  LinePlot p = error_like_plot({1.0, std::nan(""), 2.0});
  p.markers.push_back({1.0, "invalid: lost_anchors", "#d62728"});
  const std::string svg = render_line_plot(p);
  EXPECT_EQ(count(svg, "<path d=\"M"), 2);  // the marker and its legend swatch
  EXPECT_NE(svg.find(">invalid: lost_anchors<"), std::string::npos);
}

TEST(ReportSvg, ZeroBarIsAVisibleMarkerAndNanIsLabelled) {
  BarChart chart;
  chart.id = "fig-bars";
  chart.unit = " %";
  chart.decimals = 0;
  chart.y_max = 100;
  chart.bars = {{"c0", 0.0, "#aa0000"}, {"c1", 50.0, "#00aa00"}, {"c2", std::nan(""), "#0000aa"}};
  const std::string svg = render_bar_chart(chart);
  // The zero bar: a 3-unit-thick line in the bar's colour, and its value written.
  EXPECT_NE(svg.find("stroke=\"#aa0000\" stroke-width=\"3\""), std::string::npos) << svg;
  EXPECT_NE(svg.find(">0 %<"), std::string::npos);
  // The 50 % bar: a filled rectangle of half the axis height.
  const std::regex bar(
      "<rect x=\"[^\"]*\" y=\"([^\"]*)\" width=\"[^\"]*\" height=\"([^\"]*)\" "
      "fill=\"#00aa00\"");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(svg, m, bar)) << svg;
  const double height = std::stod(m[2]);
  EXPECT_NEAR(height, 0.5 * (chart.height - 42 - 34), 1.0);
  EXPECT_NE(svg.find(">50 %<"), std::string::npos);
  EXPECT_NE(svg.find(">n/a<"), std::string::npos);
  EXPECT_EQ(svg.find("fill=\"#0000aa\""), std::string::npos);
}

TEST(ReportSvg, RateBarsHaveTheirHeightIntervalAndCount) {
  const ProportionInterval half = wilson_interval(1, 2);
  RateBarChart chart;
  chart.id = "fig-rates";
  chart.groups = {"pouring", "lifting"};
  chart.series = {
      {"A", "#aa0000", 1.0, {{1, 2, half.low, half.high}, {0, 0, NAN, NAN}}},
      {"B", "#00aa00", 0.55, {{0, 3, 0.0, wilson_interval(0, 3).high}, {3, 3, 0.4, 1}}}};
  const std::string svg = render_rate_bar_chart(chart);
  // 50 %: a rectangle of 50/118 of the plot area (top 30, bottom height - 40).
  const double plot = chart.height - 40 - 30;
  const std::regex bar(
      "<rect x=\"[^\"]*\" y=\"([^\"]*)\" width=\"[^\"]*\" height=\"([^\"]*)\" "
      "fill=\"#aa0000\"/>");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(svg, m, bar)) << svg;
  EXPECT_NEAR(std::stod(m[2]), plot * 50 / 118, 0.02);
  // Its interval: a vertical line from the Wilson low to the high bound.
  const auto y_of = [&](double fraction) {
    return chart.height - 40 - plot * 100 * fraction / 118;
  };
  const std::regex whisker(
      "<line x1=\"([^\"]*)\" y1=\"([^\"]*)\" x2=\"\\1\" y2=\"([^\"]*)\" stroke=\"#000\"");
  ASSERT_TRUE(std::regex_search(svg, m, whisker)) << svg;
  EXPECT_NEAR(std::stod(m[2]), y_of(half.low), 0.02);
  EXPECT_NEAR(std::stod(m[3]), y_of(half.high), 0.02);
  for (const char* label : {">1/2<", ">50%<", ">0/0<", ">n/a<", ">0/3<", ">0%<", ">3/3<", ">100%<"})
    EXPECT_EQ(count(svg, label), 1) << label;
  // 0 %: a line in B's colour on the axis; B's shade is a lighter fill with an outline.
  EXPECT_NE(svg.find("stroke=\"#00aa00\" stroke-width=\"3\""), std::string::npos);
  EXPECT_NE(svg.find("fill=\"#00aa00\" fill-opacity=\"0.55\""), std::string::npos);
  // Three intervals of three lines each (the bar without trials has none).
  EXPECT_EQ(count(svg, "stroke=\"#000\" stroke-width=\"1.2\""), 9);
}

TEST(ReportSvg, StackedSegmentsAreProportionalToTheirCounts) {
  StackedBarChart chart;
  chart.id = "fig-stack";
  chart.classes = {{"success", "#00aa00"}, {"failure", "#aa0000"}};
  chart.bars = {{"pouring", "A", {3, 1}}, {"lifting", "", {0, 0}}};
  const std::string svg = render_stacked_bar_chart(chart);
  const std::regex segment("height=\"([^\"]*)\" fill=\"(#00aa00|#aa0000)\" stroke=\"#fff\"");
  std::vector<double> heights;
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), segment);
       it != std::sregex_iterator(); ++it)
    heights.push_back(std::stod((*it)[1]));
  ASSERT_EQ(heights.size(), 2u) << svg;  // no segment for a count of 0
  EXPECT_NEAR(heights[0], 3 * heights[1], 0.05);
  EXPECT_EQ(count(svg, ">n=4<"), 1);
  EXPECT_EQ(count(svg, ">n=0<"), 1);
  EXPECT_EQ(count(svg, "text-anchor=\"middle\" fill=\"#111\">3<"), 1);  // inside the segment
}

TEST(ReportSvg, Base64MatchesRfc4648) {
  auto b64 = [](const std::string& s) {
    return base64_encode(std::vector<unsigned char>(s.begin(), s.end()));
  };
  EXPECT_EQ(b64("Man"), "TWFu");
  EXPECT_EQ(b64("Ma"), "TWE=");
  EXPECT_EQ(b64("M"), "TQ==");
  EXPECT_EQ(b64(""), "");
  const cv::Mat image(4, 4, CV_8UC3, cv::Scalar(10, 20, 30));
  const std::string uri = png_data_uri(image);
  EXPECT_EQ(uri.rfind("data:image/png;base64,iVBORw0KGgo", 0), 0u) << uri.substr(0, 40);
  EXPECT_EQ(png_data_uri(cv::Mat()), "");
}

TEST(ReportSvg, CrowdedLabelsDoNotOverlap) {
  std::vector<double> xs, ys, ws;
  for (int i = 0; i < 30; ++i) {
    xs.push_back(100 + 9 * (i % 6));
    ys.push_back(100 + 9 * (i / 6));
    ws.push_back(i < 10 ? 11 : 18);
  }
  const auto labels = place_labels(xs, ys, ws, 13, 4, 400, 300);
  ASSERT_EQ(labels.size(), xs.size());
  for (size_t i = 0; i < labels.size(); ++i) {
    for (size_t j = i + 1; j < labels.size(); ++j)
      EXPECT_FALSE(labels[i].box.overlaps(labels[j].box)) << i << " " << j;
    for (size_t k = 0; k < xs.size(); ++k)
      EXPECT_FALSE(labels[i].box.overlaps({xs[k] - 4, ys[k] - 4, 8, 8})) << i << " on point " << k;
  }
  int leaders = 0;
  for (const auto& l : labels) leaders += l.leader ? 1 : 0;
  EXPECT_GT(leaders, 0);  // 30 labels in a 45 x 36 px cluster cannot all sit next to their point
}

}  // namespace
}  // namespace gv2r::exp
