#include "experiments/report/observation_figure.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "core/anchors/anchor_overlay.hpp"
#include "experiments/report/label_placement.hpp"
#include "experiments/report/plot_legend.hpp"
#include "experiments/report/png_data_uri.hpp"
#include "experiments/report/report_json.hpp"
#include "experiments/report/svg_canvas.hpp"

namespace gv2r::exp {
namespace {

constexpr double kViewWidth = 640;
const char* kGraspColour = "#ff2bd6";
const char* kPlannedColour = "#00e5ff";
const char* kExecutedColour = "#ffd400";

struct Projected {
  std::vector<cv::Point2d> anchors;  // O0 pixels
  std::vector<std::string> anchor_parts;
  std::vector<int> anchor_ids;
  std::vector<cv::Point2d> grasp;  // tcp, finger a, finger b, approach start
  std::vector<cv::Point2d> planned, executed;
};

std::optional<cv::Point2d> project(const core::SceneBundle& o, const Eigen::Vector3d& p_base) {
  const Eigen::Vector3d p_camera = o.T_base_camera.inverse() * p_base;
  if (p_camera.z() <= 1e-6) return std::nullopt;
  const Eigen::Vector2d uv = o.intrinsics.project(p_camera);
  return cv::Point2d(uv.x(), uv.y());
}

void project_paths(const TrialFolder& folder, Projected& out) {
  const core::SceneBundle& o = *folder.observation;
  const nlohmann::json& plan = folder.plan ? *folder.plan : nlohmann::json();
  if (field(plan, "grasp").is_object()) {
    if (const auto T = pose_or_none(field(plan, "grasp"), "T_base_tcp")) {
      const double half = 0.5 * number_or_nan(field(plan, "grasp"), "width_m");
      const Eigen::Vector3d c = T->translation(), x = T->linear().col(0), z = T->linear().col(2);
      for (const Eigen::Vector3d& p :
           {c, Eigen::Vector3d(c + half * x), Eigen::Vector3d(c - half * x),
            Eigen::Vector3d(c - 0.06 * z)})
        if (auto uv = project(o, p)) out.grasp.push_back(*uv);
      if (out.grasp.size() != 4 || !std::isfinite(half)) out.grasp.clear();
    }
  }
  if (field(plan, "tcp_trajectory").is_array())
    for (const auto& s : field(plan, "tcp_trajectory"))
      if (const auto T = pose_or_none(s, "T_base_tcp"))
        if (auto uv = project(o, T->translation())) out.planned.push_back(*uv);
  const nlohmann::json& execution = field(folder.trial, "execution");
  if (field(execution, "control").is_array())
    for (const auto& s : field(execution, "control"))
      if (string_or(s, "phase") == "follow")
        if (const auto T = pose_or_none(s, "T_base_tcp"))
          if (auto uv = project(o, T->translation())) out.executed.push_back(*uv);
}

// The region shown enlarged: masks, anchors, grasp and paths with a margin, clipped to the image.
cv::Rect2d view_region(const core::SceneBundle& o, const Projected& p) {
  cv::Rect2d box;
  bool any = false;
  auto add = [&](const cv::Point2d& q) {
    if (!o.intrinsics.contains(q.x, q.y)) return;
    box = any ? (box | cv::Rect2d(q, cv::Size2d(1, 1))) : cv::Rect2d(q, cv::Size2d(1, 1));
    any = true;
  };
  const cv::Mat mask = o.object_mask();
  if (!mask.empty() && cv::countNonZero(mask) > 0) {
    const cv::Rect r = cv::boundingRect(mask);
    add(r.tl());
    add(r.br());
  }
  for (const auto* list : {&p.anchors, &p.grasp, &p.planned, &p.executed})
    for (const auto& q : *list) add(q);
  const double W = o.intrinsics.width, H = o.intrinsics.height;
  if (!any) return {0, 0, W, H};
  const double aspect = W / H;
  double w = std::max(box.width * 1.5, W / 4), h = std::max(box.height * 1.5, H / 4);
  if (w / h < aspect)
    w = h * aspect;
  else
    h = w / aspect;
  w = std::min(w, W), h = std::min(h, H);
  const double x = std::clamp(box.x + 0.5 * box.width - 0.5 * w, 0.0, W - w);
  const double y = std::clamp(box.y + 0.5 * box.height - 0.5 * h, 0.0, H - h);
  return {x, y, w, h};
}

cv::Mat tinted_image(const core::SceneBundle& o) {
  cv::Mat out = o.rgb.clone();
  for (const core::PartMask& part : o.parts) {
    if (part.mask.size() != out.size()) continue;
    cv::Mat colour(out.size(), out.type(), core::part_colour(part.name));
    cv::Mat blended;
    cv::addWeighted(out, 0.55, colour, 0.45, 0, blended);
    blended.copyTo(out, part.mask);
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(part.mask.clone(), contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
    cv::drawContours(out, contours, -1, core::part_colour(part.name), 1, cv::LINE_AA);
  }
  return out;
}

std::vector<std::pair<double, double>> to_view(const std::vector<cv::Point2d>& points,
                                               const cv::Rect2d& region, double scale) {
  std::vector<std::pair<double, double>> out;
  for (const auto& q : points) out.emplace_back((q.x - region.x) * scale, (q.y - region.y) * scale);
  return out;
}

void draw_paths_and_grasp(SvgCanvas& svg, const Projected& p, const cv::Rect2d& region,
                          double scale) {
  const Stroke halo{"#000", 4.5, "", 0.55};
  // The planned path wide, the executed one narrow and dashed on top: both stay visible where
  // the execution follows the plan.
  for (const auto& [points, colour, dash, width] :
       {std::tuple{&p.planned, kPlannedColour, "", 4.5},
        std::tuple{&p.executed, kExecutedColour, "5 4", 1.8}}) {
    const auto view = to_view(*points, region, scale);
    svg.polyline(view, Stroke{"#000", width + 2.5, "", 0.55});
    svg.polyline(view, Stroke{colour, width, dash});
    if (!view.empty()) {
      svg.circle(view.front().first, view.front().second, 4, colour, &halo);
      svg.rect(view.back().first - 4, view.back().second - 4, 8, 8, colour);
    }
  }
  if (p.grasp.size() == 4) {
    const auto g = to_view(p.grasp, region, scale);
    for (const Stroke& s : {Stroke{"#000", 5.0, "", 0.6}, Stroke{kGraspColour, 2.5}}) {
      svg.line(g[1].first, g[1].second, g[2].first, g[2].second, s);
      svg.line(g[3].first, g[3].second, g[0].first, g[0].second, s);
    }
    for (int k : {1, 2}) svg.circle(g[k].first, g[k].second, 4.5, kGraspColour, &halo);
  }
}

void draw_anchors(SvgCanvas& svg, const Projected& p, const cv::Rect2d& region, double scale,
                  double height) {
  const auto view = to_view(p.anchors, region, scale);
  std::vector<double> xs, ys, ws;
  for (size_t i = 0; i < view.size(); ++i) {
    xs.push_back(view[i].first);
    ys.push_back(view[i].second);
    ws.push_back(6.4 * std::to_string(p.anchor_ids[i]).size() + 5);
  }
  const auto labels = place_labels(xs, ys, ws, 13, 4.5, kViewWidth, height);
  for (size_t i = 0; i < view.size(); ++i) {
    const LabelBox& b = labels[i].box;
    if (labels[i].leader)
      svg.line(xs[i], ys[i], b.x + 0.5 * b.w, b.y + 0.5 * b.h, Stroke{"#fff", 1.0, "", 0.9});
    svg.rect(b.x, b.y, b.w, b.h, "#000", nullptr, 0.62);
    svg.text(b.x + 0.5 * b.w, b.y + b.h - 3, std::to_string(p.anchor_ids[i]), 10.5, "middle",
             "#fff");
  }
  const Stroke ring{"#000", 1.2};
  for (size_t i = 0; i < view.size(); ++i)
    svg.circle(xs[i], ys[i], 3.6, part_colour_hex(p.anchor_parts[i]), &ring);
}

std::vector<LegendEntry> legend(const TrialFolder& folder, const Projected& p) {
  std::vector<LegendEntry> entries;
  for (const core::PartMask& part : folder.observation->parts)
    entries.push_back(
        {"part '" + part.name + "'", part_colour_hex(part.name), false, LegendEntry::kBox});
  if (!p.anchors.empty())
    entries.push_back(
        {std::to_string(p.anchors.size()) + " anchors (id)", "#888", false, LegendEntry::kDot});
  if (!p.grasp.empty())
    entries.push_back(
        {"selected grasp (fingers, approach)", kGraspColour, false, LegendEntry::kLine});
  if (!p.planned.empty())
    entries.push_back(
        {"planned TCP path (o start, [] end)", kPlannedColour, false, LegendEntry::kLine});
  if (!p.executed.empty())
    entries.push_back({"executed TCP path", kExecutedColour, true, LegendEntry::kLine});
  return entries;
}

}  // namespace

std::string part_colour_hex(const std::string& part) {
  const cv::Scalar c = core::part_colour(part);
  char text[8];
  std::snprintf(text, sizeof(text), "#%02x%02x%02x", static_cast<int>(c[2]), static_cast<int>(c[1]),
                static_cast<int>(c[0]));
  return text;
}

void add_observation_figure(const TrialFolder& folder, HtmlPage& page) {
  if (!folder.observation) {
    page.missing("No first-frame figure: " + folder.problem("observation"));
    return;
  }
  const core::SceneBundle& o = *folder.observation;
  Projected p;
  const VerifiedBatch* batch = folder.selected_batch();
  if (!batch && !folder.batches.empty()) batch = &folder.batches.front();
  if (batch)
    for (const core::Anchor& a : batch->result.anchors) {
      p.anchors.emplace_back(a.uv.x(), a.uv.y());
      p.anchor_parts.push_back(a.part);
      p.anchor_ids.push_back(a.id);
    }
  project_paths(folder, p);
  const cv::Rect2d region = view_region(o, p);
  const double scale = kViewWidth / region.width;
  const double view_h = region.height * scale;
  const auto entries = legend(folder, p);
  const int rows = legend_row_count(entries, kViewWidth - 10);
  const double legend_h = 10 + 16 * rows;
  SvgCanvas svg(kViewWidth, view_h + legend_h, "fig-observation",
                "First frame O0 with masks, anchors, grasp and TCP paths");
  const cv::Rect pixels(cvFloor(region.x), cvFloor(region.y), cvCeil(region.width),
                        cvCeil(region.height));
  const cv::Mat tinted = tinted_image(o);
  const cv::Rect clipped = pixels & cv::Rect(0, 0, tinted.cols, tinted.rows);
  svg.image(0, 0, kViewWidth, view_h, png_data_uri(tinted(clipped)));
  draw_paths_and_grasp(svg, p, region, scale);
  draw_anchors(svg, p, region, scale, view_h);
  svg.rect(0, view_h, kViewWidth, legend_h, "#fff");
  draw_legend(svg, entries, 6, view_h + 16, kViewWidth - 10);
  std::string caption =
      "O0 (observation/rgb.png), region x " + std::to_string(clipped.x) + "-" +
      std::to_string(clipped.x + clipped.width) + ", y " + std::to_string(clipped.y) + "-" +
      std::to_string(clipped.y + clipped.height) + " px of " + std::to_string(o.intrinsics.width) +
      "x" + std::to_string(o.intrinsics.height) +
      ", enlarged. Paths and grasp are projected through the calibrated "
      "T_base_camera and the intrinsics of camera.json.";
  page.figure(svg.str(), caption);
  SvgCanvas full(320, 320.0 * o.intrinsics.height / o.intrinsics.width, "fig-observation-full",
                 "Whole first frame");
  const double s = 320.0 / o.intrinsics.width;
  full.image(0, 0, full.width(), full.height(), png_data_uri(tinted));
  full.raw("<rect x=\"" + svg_number(region.x * s) + "\" y=\"" + svg_number(region.y * s) +
           "\" width=\"" + svg_number(region.width * s) + "\" height=\"" +
           svg_number(region.height * s) +
           "\" fill=\"none\" stroke=\"#ffd400\" stroke-width=\"2\"/>\n");
  page.figure(full.str(), "The whole first frame; the box is the enlarged region.");
  if (!batch) page.missing("No anchors drawn: " + folder.problem("verify"));
  if (!folder.plan) page.missing("No grasp or planned path drawn: " + folder.problem("plan"));
}

}  // namespace gv2r::exp
