#include "experiments/report/verification_plots.hpp"

#include <cmath>

#include "core/verify/verify_params.hpp"
#include "experiments/report/line_plot.hpp"
#include "experiments/report/svg_canvas.hpp"

namespace gv2r::exp {
namespace {

std::vector<XMarker> invalid_markers(const core::CandidateResult& c) {
  std::vector<XMarker> markers;
  for (const core::FrameEstimate& f : c.frames)
    if (!f.valid) {
      const std::string fault = core::to_string(f.fault);
      markers.push_back({static_cast<double>(f.t), "invalid: " + fault, fault_colour(fault)});
    }
  return markers;
}

LinePlot error_plot(const core::CandidateResult& c, const core::VerifyParams& v) {
  LinePlot p;
  p.id = "fig-error-" + c.name;
  p.title = c.name + ": reprojection error e per frame";
  p.x_label = "video frame t";
  p.y_label = "e (px)";
  LineSeries e{"e (valid frames)", "#1f77b4"};
  for (const core::FrameEstimate& f : c.frames) {
    e.x.push_back(f.t);
    e.y.push_back(f.valid ? f.reprojection_error_px : std::nan(""));
  }
  e.dots = c.frames.size() <= 80;
  p.series.push_back(e);
  p.thresholds.push_back({v.eps_max_px, "eps_max", "#d62728"});
  p.thresholds.push_back({v.eps_mean_px, "eps_mean", "#ff7f0e"});
  if (std::isfinite(c.e_mean) && c.r_valid > 0)
    p.thresholds.push_back({c.e_mean, "e_mean of " + c.name, "#1f77b4"});
  p.markers = invalid_markers(c);
  p.y_min = 0.0;
  return p;
}

LinePlot inlier_plot(const core::CandidateResult& c, const core::VerifyParams& v, int anchors) {
  LinePlot p;
  p.id = "fig-inliers-" + c.name;
  p.title = c.name + ": RANSAC inliers and visible anchors";
  p.x_label = "video frame t";
  p.y_label = "anchors";
  LineSeries inliers{"inliers", "#2ca02c"}, visible{"visible", "#9467bd"};
  visible.dashed = true;
  bool any_visible = false;
  for (const core::FrameEstimate& f : c.frames) {
    inliers.x.push_back(f.t);
    inliers.y.push_back(f.inliers);
    visible.x.push_back(f.t);
    visible.y.push_back(f.visible >= 0 ? f.visible : std::nan(""));
    any_visible = any_visible || f.visible >= 0;
  }
  p.series.push_back(inliers);
  if (any_visible) p.series.push_back(visible);
  if (anchors > 0) {
    p.thresholds.push_back({static_cast<double>(anchors), "all anchors", "#555"});
    p.thresholds.push_back(
        {std::ceil(v.min_anchor_survival * anchors), "survival bound", "#d62728"});
  }
  p.markers = invalid_markers(c);
  p.y_min = 0.0;
  return p;
}

// Consecutive invalid frames of one fault, as table rows (the first frame's reason shown).
std::vector<std::vector<std::string>> invalid_runs(const core::CandidateResult& c) {
  std::vector<std::vector<std::string>> rows;
  size_t i = 0;
  while (i < c.frames.size()) {
    const core::FrameEstimate& f = c.frames[i];
    if (f.valid) {
      ++i;
      continue;
    }
    size_t j = i;
    bool same_reason = true;
    while (j + 1 < c.frames.size() && !c.frames[j + 1].valid && c.frames[j + 1].fault == f.fault) {
      ++j;
      same_reason = same_reason && c.frames[j].invalid_reason == f.invalid_reason;
    }
    const std::string span =
        i == j ? std::to_string(f.t) : std::to_string(f.t) + "-" + std::to_string(c.frames[j].t);
    rows.push_back(
        {span, std::to_string(j - i + 1), core::to_string(f.fault),
         f.invalid_reason + (same_reason ? "" : " (first frame of the run; the others differ)")});
    i = j + 1;
  }
  return rows;
}

}  // namespace

std::string fault_colour(const std::string& fault) {
  if (fault == "lost_anchors") return "#d62728";
  if (fault == "degenerate") return "#8c564b";
  if (fault == "reprojection") return "#ff7f0e";
  if (fault == "ambiguous") return "#e377c2";
  if (fault == "ill_conditioned") return "#7f7f7f";
  if (fault == "nonrigid") return "#9467bd";
  return "#17becf";
}

void add_verification_plots(const TrialFolder& folder, HtmlPage& page) {
  if (folder.batches.empty()) {
    page.missing("No verification figures: " + folder.problem("verify"));
    return;
  }
  const int width = folder.observation ? folder.observation->intrinsics.width
                                       : folder.config.get<int>("sim.image_width");
  core::VerifyParams params;
  try {
    params = core::VerifyParams::from_config(folder.config).at_image_width(width);
  } catch (const std::exception& e) {
    page.missing(std::string("verify parameters of trial.json config unreadable: ") + e.what());
  }
  page.paragraph("Thresholds at the image width " + std::to_string(width) + " px: eps_mean " +
                 svg_number(params.eps_mean_px) + " px, eps_max " + svg_number(params.eps_max_px) +
                 " px (verify.*_px hold at " + svg_number(params.reference_width_px) +
                 " px and scale with the width).");
  for (const VerifiedBatch& batch : folder.batches)
    for (const core::CandidateResult& c : batch.result.candidates) {
      page.raw("<h3 id=\"verify-" + escape_xml(c.name) + "\">" + escape_xml(c.name) + " (" +
               batch.name + "): " +
               (c.accepted ? "accepted" : "rejected: " + escape_xml(c.reject_reason.value_or(""))) +
               "</h3>\n");
      if (c.frames.empty()) {
        page.missing(c.name + ": no per-frame estimates in " + batch.name + "/result.json");
        continue;
      }
      const int anchors = static_cast<int>(batch.result.anchors.size());
      page.figure(render_line_plot(error_plot(c, params)),
                  "Gaps and markers under the axis are invalid frames (no pose: e is null).");
      page.figure(render_line_plot(inlier_plot(c, params, anchors)),
                  "A frame whose consensus holds fewer than the survival bound is invalid.");
      const auto runs = invalid_runs(c);
      if (!runs.empty()) page.raw(html_table({"frames", "count", "fault", "invalid_reason"}, runs));
    }
}

}  // namespace gv2r::exp
