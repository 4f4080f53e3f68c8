#include "experiments/metrics.hpp"

#include <cmath>

#include "experiments/wilson_interval.hpp"

namespace gv2r::exp {
namespace {

MetricInfo mean_metric(std::string id, std::string label, std::string unit, int decimals,
                       bool percent, bool higher_is_better,
                       std::function<double(const TrialRecord&)> value) {
  MetricInfo metric;
  metric.id = std::move(id);
  metric.label = std::move(label);
  metric.unit = std::move(unit);
  metric.aggregation = Aggregation::mean;
  metric.decimals = decimals;
  metric.percent = percent;
  metric.higher_is_better = higher_is_better;
  metric.value = std::move(value);
  return metric;
}

MetricInfo time_metric(std::string id, std::string label, double ModuleTimes::*field) {
  return mean_metric(std::move(id), std::move(label), "s", -1, false, false,
                     [field](const TrialRecord& r) { return r.times.*field; });
}

MetricInfo ratio_metric(std::string id, std::string label, bool higher_is_better,
                        std::function<double(const TrialRecord&)> numerator,
                        std::function<double(const TrialRecord&)> denominator) {
  MetricInfo metric;
  metric.id = std::move(id);
  metric.label = std::move(label);
  metric.aggregation = Aggregation::ratio_of_sums;
  metric.percent = true;
  metric.decimals = 0;
  metric.higher_is_better = higher_is_better;
  metric.value = std::move(numerator);
  metric.denominator = std::move(denominator);
  return metric;
}

// The semantic screen against the ground truth: false accepts of the semantically wrong
// candidates, false rejects of the right ones, and how often the selection was a wrong one.
void add_screen_metrics(std::vector<MetricInfo>& metrics) {
  metrics.push_back(ratio_metric(
      "screen_false_accept_rate", "Screen false accepts", false,
      [](const TrialRecord& r) { return r.screen_false_accepts; },
      [](const TrialRecord& r) { return r.semantically_wrong; }));
  metrics.push_back(ratio_metric(
      "screen_false_reject_rate", "Screen false rejects", false,
      [](const TrialRecord& r) { return r.screen_false_rejects; },
      [](const TrialRecord& r) { return r.candidates_drawn - r.semantically_wrong; }));
  metrics.push_back(mean_metric("wrong_semantics_selected", "Wrong semantics selected", "", 0, true,
                                false, [](const TrialRecord& r) {
                                  if (!r.selected_wrong_semantics) return kNotMeasured;
                                  return *r.selected_wrong_semantics ? 1.0 : 0.0;
                                }));
}

std::vector<MetricInfo> build_catalogue() {
  std::vector<MetricInfo> metrics;
  MetricInfo success;
  success.id = "success";
  success.label = "Success";
  success.aggregation = Aggregation::success_rate;
  success.percent = true;
  success.decimals = 0;
  success.higher_is_better = true;
  success.value = [](const TrialRecord& r) { return r.success ? 1.0 : 0.0; };
  metrics.push_back(success);

  metrics.push_back(mean_metric("candidates_drawn", "Avg. samples", "", 1, false, false,
                                [](const TrialRecord& r) { return double(r.candidates_drawn); }));
  MetricInfo pass;
  pass.id = "pass_rate";
  pass.label = "Pass rate";
  pass.aggregation = Aggregation::ratio_of_sums;
  pass.percent = true;
  pass.decimals = 0;
  pass.higher_is_better = true;
  pass.value = [](const TrialRecord& r) { return double(r.candidates_accepted); };
  pass.denominator = [](const TrialRecord& r) { return double(r.candidates_drawn); };
  metrics.push_back(pass);

  metrics.push_back(mean_metric("reprojection_error_px", "Mean reproj. err.", "px", 1, false, false,
                                [](const TrialRecord& r) { return r.reprojection_error_px; }));
  metrics.push_back(mean_metric("anchor_survival", "Survival", "", 1, true, true,
                                [](const TrialRecord& r) { return r.anchor_survival; }));
  metrics.push_back(mean_metric("valid_pnp_rate", "Valid PnP", "", 1, true, true,
                                [](const TrialRecord& r) { return r.valid_pnp_rate; }));
  metrics.push_back(mean_metric("rotation_error_deg", "Rot. err.", "deg", 1, false, false,
                                [](const TrialRecord& r) { return r.rotation_error_deg; }));
  metrics.push_back(mean_metric("translation_error_mm", "Trans. err.", "mm", 1, false, false,
                                [](const TrialRecord& r) { return r.translation_error_mm; }));
  metrics.push_back(mean_metric("depth_error_compensated_mm", "Depth-axis err. (comp.)", "mm", 2,
                                false, false,
                                [](const TrialRecord& r) { return r.depth_error_compensated_mm; }));
  metrics.push_back(
      mean_metric("depth_error_uncompensated_mm", "Depth-axis err. (uncomp.)", "mm", 2, false,
                  false, [](const TrialRecord& r) { return r.depth_error_uncompensated_mm; }));
  add_screen_metrics(metrics);
  metrics.push_back(time_metric("time_video_s", "Video gen./prep.", &ModuleTimes::video_s));
  metrics.push_back(time_metric("time_anchors_s", "Anchor generation", &ModuleTimes::anchors_s));
  metrics.push_back(time_metric("time_tracking_s", "Tracking", &ModuleTimes::tracking_s));
  metrics.push_back(time_metric("time_pnp_s", "PnP/RANSAC", &ModuleTimes::pnp_s));
  metrics.push_back(time_metric("time_grasp_s", "Grasp selection", &ModuleTimes::grasp_s));
  metrics.push_back(time_metric("time_ik_s", "IK+smoothing", &ModuleTimes::ik_s));
  metrics.push_back(time_metric("time_execution_s", "Execution", &ModuleTimes::execution_s));
  metrics.push_back(mean_metric("time_pre_execution_s", "Total latency", "s", -1, false, false,
                                [](const TrialRecord& r) { return r.times.pre_execution_s(); }));
  metrics.push_back(mean_metric("wall_time_s", "Wall time", "s", -1, false, false,
                                [](const TrialRecord& r) { return r.wall_time_s; }));
  return metrics;
}

}  // namespace

const std::vector<MetricInfo>& metric_catalogue() {
  static const std::vector<MetricInfo> metrics = build_catalogue();
  return metrics;
}

const MetricInfo* find_metric(const std::string& id) {
  for (const auto& metric : metric_catalogue())
    if (metric.id == id) return &metric;
  return nullptr;
}

std::string metric_names() {
  std::string names;
  for (const auto& metric : metric_catalogue()) names += (names.empty() ? "" : ", ") + metric.id;
  return names;
}

MetricValue aggregate_metric(const MetricInfo& metric,
                             const std::vector<const TrialRecord*>& trials) {
  MetricValue result;
  switch (metric.aggregation) {
    case Aggregation::success_rate: {
      int successes = 0;
      for (const auto* trial : trials) successes += trial->success ? 1 : 0;
      result.n = static_cast<int>(trials.size());
      result.count = successes;
      if (result.n > 0) {
        result.has_value = true;
        result.value = double(successes) / result.n;
        const auto interval = wilson_interval(successes, result.n);
        result.ci_low = interval.low;
        result.ci_high = interval.high;
      }
      break;
    }
    case Aggregation::mean: {
      double sum = 0.0;
      for (const auto* trial : trials) {
        const double v = metric.value(*trial);
        if (std::isnan(v)) continue;
        sum += v;
        ++result.n;
      }
      if (result.n > 0) {
        result.has_value = true;
        result.value = sum / result.n;
      }
      break;
    }
    case Aggregation::ratio_of_sums: {
      double numerator = 0.0;
      double denominator = 0.0;
      for (const auto* trial : trials) {
        const double n = metric.value(*trial), d = metric.denominator(*trial);
        if (std::isnan(n) || std::isnan(d)) continue;  // not measured in this trial
        numerator += n;
        denominator += d;
      }
      result.count = numerator;
      result.n = static_cast<int>(denominator);
      if (denominator > 0.0) {
        result.has_value = true;
        result.value = numerator / denominator;
      }
      break;
    }
  }
  return result;
}

}  // namespace gv2r::exp
