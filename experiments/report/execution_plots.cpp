#include "experiments/report/execution_plots.hpp"

#include <algorithm>
#include <cmath>

#include "experiments/report/line_plot.hpp"
#include "experiments/report/report_json.hpp"
#include "experiments/report/svg_canvas.hpp"

namespace gv2r::exp {
namespace {

struct JointSeries {
  std::vector<double> t;
  std::vector<std::vector<double>> q;  // per joint
};

JointSeries planned_joints(const nlohmann::json& plan, double offset_s, int dof) {
  JointSeries s;
  s.q.resize(dof);
  const nlohmann::json& points = field(field(plan, "joint_trajectory"), "points");
  if (!points.is_array()) return s;
  for (const auto& point : points) {
    const auto q = numbers_or_empty(point, "q");
    if (static_cast<int>(q.size()) != dof) continue;
    s.t.push_back(offset_s + number_or_nan(point, "t"));
    for (int k = 0; k < dof; ++k) s.q[k].push_back(q[k]);
  }
  return s;
}

// The joints of trial.json's execution samples under `key`: "control" (commanded) or
// "joint_states" (measured).
JointSeries executed_joints(const nlohmann::json& execution, const char* key, int dof) {
  JointSeries s;
  s.q.resize(dof);
  if (!field(execution, key).is_array()) return s;
  for (const auto& sample : field(execution, key)) {
    const auto q = numbers_or_empty(sample, "q");
    if (static_cast<int>(q.size()) != dof) continue;
    s.t.push_back(number_or_nan(sample, "t"));
    for (int k = 0; k < dof; ++k) s.q[k].push_back(q[k]);
  }
  return s;
}

LinePlot joint_plot(const std::string& name, int k, bool planned_only) {
  LinePlot p;
  p.id = "fig-joint-" + std::to_string(k + 1);
  p.title = name;
  p.x_label = planned_only ? "trajectory time (s)" : "time since the pre-grasp (s)";
  p.y_label = "rad";
  p.width = 360;
  p.height = 230;
  return p;
}

// The URDF limits as threshold lines, the y range on the data with a margin (limits far away
// are then off the plot) and the closest approach to a limit in the title.
void add_limits(LinePlot& p, const core::ChainJoint& joint) {
  double lo = INFINITY, hi = -INFINITY;
  for (const LineSeries& s : p.series)
    for (double q : s.y)
      if (std::isfinite(q)) lo = std::min(lo, q), hi = std::max(hi, q);
  if (!(lo <= hi)) return;
  const double pad = std::max(0.25, 0.3 * (hi - lo));
  p.y_min = std::max(lo - pad, joint.lower_rad - 0.05);
  p.y_max = std::min(hi + pad, joint.upper_rad + 0.05);
  p.thresholds.push_back({joint.lower_rad, "URDF limit", "#d62728"});
  p.thresholds.push_back({joint.upper_rad, "", "#d62728"});
  const double margin = std::min(lo - joint.lower_rad, joint.upper_rad - hi);
  p.title += ": " + svg_number(margin, 2) + " rad from its " +
             (lo - joint.lower_rad < joint.upper_rad - hi ? "lower" : "upper") + " limit";
}

}  // namespace

void add_joint_plots(const TrialFolder& folder, const core::KinematicChain* chain, HtmlPage& page) {
  const nlohmann::json plan = folder.plan.value_or(nlohmann::json::object());
  const nlohmann::json& execution = field(folder.trial, "execution");
  std::vector<std::string> names;
  if (field(plan, "joint_names").is_array())
    for (const auto& n : field(plan, "joint_names"))
      names.push_back(n.is_string() ? n.get<std::string>() : "?");
  if (names.empty() && chain) names = chain->joint_names();
  const int dof = static_cast<int>(names.size());
  const double start = execution.is_object() ? number_or_nan(execution, "follow_start_s") : 0.0;
  const JointSeries planned = planned_joints(plan, std::isfinite(start) ? start : 0.0, dof);
  const JointSeries commanded =
      execution.is_object() ? executed_joints(execution, "control", dof) : JointSeries{};
  const JointSeries measured =
      execution.is_object() ? executed_joints(execution, "joint_states", dof) : JointSeries{};
  if (dof == 0 || (planned.t.empty() && commanded.t.empty())) {
    page.missing("No joint trajectory: " +
                 (folder.plan ? std::string("plan.json has no joint trajectory and trial.json no "
                                            "execution.control")
                              : folder.problem("plan")));
    return;
  }
  if (!chain) page.missing("Joint limits not drawn: the robot model could not be loaded.");
  for (int k = 0; k < dof; ++k) {
    LinePlot p = joint_plot(names[k], k, commanded.t.empty());
    if (!commanded.t.empty())
      p.series.push_back({"commanded", "#1f77b4", commanded.t, commanded.q[k]});
    if (!measured.t.empty()) {
      LineSeries m{"measured", "#2ca02c", measured.t, measured.q[k]};
      m.dots = true;
      m.width = 0.8;
      p.series.push_back(m);
    }
    LineSeries plan_series{"planned", "#ff7f0e", planned.t, planned.q[k]};
    plan_series.dashed = true;
    if (!planned.t.empty()) p.series.push_back(plan_series);
    if (chain && k < chain->dof()) add_limits(p, chain->joints()[k]);
    const std::string limits =
        chain && k < chain->dof() ? "URDF limits [" + svg_number(chain->joints()[k].lower_rad, 2) +
                                        ", " + svg_number(chain->joints()[k].upper_rad, 2) + "] rad"
                                  : "no limits";
    page.figure(render_line_plot(p), limits);
  }
}

void add_depth_plot(const TrialFolder& folder, HtmlPage& page) {
  const nlohmann::json& execution = field(folder.trial, "execution");
  if (!field(execution, "measurements").is_array() || field(execution, "measurements").empty()) {
    page.missing(
        "No depth-compensation record: trial.json has no execution.measurements (no "
        "execution, or a trial written before they were recorded).");
    return;
  }
  LinePlot p;
  p.id = "fig-depth";
  p.title = "Depth compensation: measured error e_d and commanded correction";
  p.x_label = "trajectory time (s)";
  p.y_label = "mm along the camera axis";
  p.height = 300;
  LineSeries error{"measured e_d (held object)", "#1f77b4"}, correction{"correction", "#2ca02c"};
  error.dots = true;
  for (const auto& m : field(execution, "measurements")) {
    const double t = number_or_nan(m, "t");
    error.x.push_back(t);
    error.y.push_back(number_or_nan(m, "depth_error_mm"));  // null: not measured, a gap
    correction.x.push_back(t);
    correction.y.push_back(number_or_nan(m, "correction_mm"));
    if (!bool_or(m, "measured", false)) p.markers.push_back({t, "not measured", "#d62728"});
  }
  p.series = {error, correction};
  const double d_max_mm = 1000.0 * folder.config.get<double>("depth_compensation.max_correction_m");
  p.thresholds = {{d_max_mm, "+d_max", "#d62728"}, {-d_max_mm, "-d_max", "#d62728"}};
  const bool on = folder.config.get<bool>("depth_compensation.enabled");
  page.figure(render_line_plot(p),
              std::string("Compensation ") + (on ? "on" : "off (measured only)") +
                  "; one sample per camera read (depth_compensation.measure_period_s).");
}

}  // namespace gv2r::exp
