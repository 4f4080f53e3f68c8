#include "experiments/report/motion_plots.hpp"

#include <cmath>

#include "core/io/json_file.hpp"
#include "experiments/report/line_plot.hpp"
#include "experiments/report/report_json.hpp"
#include "experiments/report/svg_canvas.hpp"

namespace gv2r::exp {
namespace {

const char* kAxisColours[3] = {"#d62728", "#2ca02c", "#1f77b4"};
const char* kAxisNames[3] = {"x", "y", "z"};
constexpr double kRadToDeg = 180.0 / M_PI;

struct MotionTrace {
  std::vector<double> t, rotation_deg;
  std::vector<double> d_mm[3];  // centroid displacement, base frame
};

void append(MotionTrace& m, double t, const core::Pose& dT_base, const Eigen::Vector3d& c_base) {
  const Eigen::Vector3d d = 1000.0 * (dT_base * c_base - c_base);
  m.t.push_back(t);
  for (int k = 0; k < 3; ++k) m.d_mm[k].push_back(d[k]);
  m.rotation_deg.push_back(kRadToDeg * core::rotation_angle(dT_base.linear()));
}

// The stand-in's true motion in the base frame of the calibrated camera the pipeline used.
std::optional<MotionTrace> ground_truth_trace(const TrialFolder& folder, const std::string& name,
                                              const Eigen::Vector3d& c_base, std::string& note) {
  if (folder.ground_truth_dir.empty()) {
    note = folder.problem("ground_truth");
    return std::nullopt;
  }
  try {
    const nlohmann::json gt = core::read_json_file(folder.ground_truth_dir / (name + ".json"));
    const core::Pose& T_bc = folder.observation->T_base_camera;
    MotionTrace m;
    for (const auto& s : gt.at("motion"))
      if (const auto dT_camera = pose_or_none(s, "dT_camera"))
        append(m, s.at("t").get<double>(), T_bc * *dT_camera * T_bc.inverse(), c_base);
    return m;
  } catch (const std::exception& e) {
    note = e.what();
    return std::nullopt;
  }
}

LinePlot motion_plot(const std::string& id, const std::string& title, const std::string& y_label) {
  LinePlot p;
  p.id = id;
  p.title = title;
  p.x_label = "video frame t";
  p.y_label = y_label;
  return p;
}

// Axis k of the TCP positions of trial.json samples ({"t", "T_base_tcp"}), named "<axis> <kind>".
LineSeries tcp_axis(const nlohmann::json& samples, int k, const std::string& kind) {
  LineSeries axis{std::string(kAxisNames[k]) + " " + kind, kAxisColours[k]};
  if (!samples.is_array()) return axis;
  for (const auto& s : samples) {
    const auto T = pose_or_none(s, "T_base_tcp");
    axis.x.push_back(number_or_nan(s, "t"));
    axis.y.push_back(T ? T->translation()[k] : std::nan(""));
  }
  return axis;
}

}  // namespace

void add_object_motion_plots(const TrialFolder& folder, HtmlPage& page) {
  const VerifiedBatch* batch = folder.selected_batch();
  if (!batch || batch->result.motion.empty()) {
    page.missing("No recovered object motion: no candidate was selected" +
                 (folder.batches.empty() ? " (" + folder.problem("verify") + ")" : std::string()) +
                 ".");
    return;
  }
  if (!folder.observation) {
    page.missing("No recovered object motion: " + folder.problem("observation"));
    return;
  }
  const core::VerificationResult& r = batch->result;
  Eigen::Vector3d c_camera = Eigen::Vector3d::Zero();
  for (const core::Anchor& a : r.anchors) c_camera += a.p_camera;
  if (!r.anchors.empty()) c_camera /= static_cast<double>(r.anchors.size());
  const Eigen::Vector3d c_base = folder.observation->T_base_camera * c_camera;
  MotionTrace recovered;
  std::vector<XMarker> filled;
  for (const core::MotionSample& s : r.motion) {
    append(recovered, s.t, s.dT_base, c_base);
    if (!s.verified) filled.push_back({static_cast<double>(s.t), "filled (not verified)", "#999"});
  }
  std::string note;
  const auto truth = ground_truth_trace(folder, *r.selected, c_base, note);
  LinePlot translation =
      motion_plot("fig-motion-translation",
                  *r.selected + ": anchor-centroid displacement (base frame)", "displacement (mm)");
  LinePlot rotation = motion_plot("fig-motion-rotation",
                                  *r.selected + ": rotation angle of dT_base", "rotation (deg)");
  for (int k = 0; k < 3; ++k) {
    translation.series.push_back({std::string(kAxisNames[k]) + " recovered", kAxisColours[k],
                                  recovered.t, recovered.d_mm[k]});
    if (truth) {
      LineSeries gt{std::string(kAxisNames[k]) + " ground truth (evaluation only)", kAxisColours[k],
                    truth->t, truth->d_mm[k]};
      gt.dashed = true;
      gt.width = 1.2;
      translation.series.push_back(gt);
    }
  }
  rotation.series.push_back({"recovered", "#1f77b4", recovered.t, recovered.rotation_deg});
  if (truth) {
    LineSeries gt{"ground truth (evaluation only)", "#111", truth->t, truth->rotation_deg};
    gt.dashed = true;
    rotation.series.push_back(gt);
  }
  translation.markers = rotation.markers = filled;
  translation.height = 320;
  rotation.height = 320;
  page.figure(render_line_plot(translation),
              "Smoothed motion of the selected candidate (result.json motion) applied to the "
              "anchors' centroid. Markers: frames filled by interpolation.");
  page.figure(render_line_plot(rotation), "Rotation angle of dT_base(t).");
  if (!truth) page.missing("No ground truth overlay: " + note);
}

void add_tcp_plot(const TrialFolder& folder, HtmlPage& page) {
  const nlohmann::json& execution = field(folder.trial, "execution");
  if (!field(execution, "control").is_array() || field(execution, "control").empty()) {
    page.missing(
        "No executed TCP motion: trial.json has no execution.control (the trial did not "
        "execute, or was written before the executed trajectory was recorded).");
    return;
  }
  LinePlot p;
  p.id = "fig-tcp";
  p.title = "TCP position: commanded, measured and planned";
  p.x_label = "time since the pre-grasp (s)";
  p.y_label = "position in the base frame (m)";
  p.height = 300;
  // One pass over the control samples: a marker and a caption entry at each phase start.
  std::string phase, phases;
  for (const auto& s : field(execution, "control"))
    if (string_or(s, "phase") != phase) {
      phase = string_or(s, "phase");
      const double t = number_or_nan(s, "t");
      p.markers.push_back({t, "phase start", "#555"});
      phases += (phases.empty() ? "" : ", ") + phase + " " + svg_number(t, 2) + " s";
    }
  for (int k = 0; k < 3; ++k) {
    LineSeries commanded = tcp_axis(field(execution, "control"), k, "commanded");
    commanded.width = 1.2;
    p.series.push_back(commanded);
    LineSeries measured = tcp_axis(field(execution, "joint_states"), k, "measured");
    measured.dots = true;
    measured.width = 0.8;
    if (!measured.x.empty()) p.series.push_back(measured);
  }
  const nlohmann::json plan = folder.plan.value_or(nlohmann::json::object());
  const auto waypoint_t = numbers_or_empty(field(plan, "joint_trajectory"), "waypoint_time_s");
  const double start = number_or_nan(execution, "follow_start_s");
  if (field(plan, "tcp_trajectory").is_array() &&
      field(plan, "tcp_trajectory").size() == waypoint_t.size() && std::isfinite(start)) {
    for (int k = 0; k < 3; ++k) {
      LineSeries planned{std::string(kAxisNames[k]) + " planned", kAxisColours[k]};
      planned.dashed = true;
      planned.width = 1.2;
      for (size_t i = 0; i < waypoint_t.size(); ++i)
        if (const auto T = pose_or_none(field(plan, "tcp_trajectory")[i], "T_base_tcp")) {
          planned.x.push_back(start + waypoint_t[i]);
          planned.y.push_back(T->translation()[k]);
        }
      p.series.push_back(planned);
    }
  }
  page.figure(
      render_line_plot(p),
      "Phase starts (markers): " + phases +
          ". Commanded = the joint targets streamed, measured = the joint states the arm reported "
          "at each camera read; both through FK.");
}

}  // namespace gv2r::exp
