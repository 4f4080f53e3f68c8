#pragma once
// The metrics a table can show, each computed from trials.csv records only.

#include <functional>
#include <string>
#include <vector>

#include "experiments/trial.hpp"

namespace gv2r::exp {

enum class Aggregation {
  success_rate,   // successes / trials, with a 95 % Wilson interval
  mean,           // mean over the trials that measured it (NaN skipped)
  ratio_of_sums,  // sum(numerator) / sum(denominator) over the trials that measured both
};

struct MetricInfo {
  std::string id;     // as written in definitions: "success", "pass_rate", ...
  std::string label;  // column/row label, the paper's wording where it has one
  std::string unit;   // appended to values: "px", "mm", "s", "" (percentages carry "%")
  Aggregation aggregation = Aggregation::mean;
  bool percent = false;  // value is a fraction shown as a percentage
  int decimals = 1;      // digits after the point (percent: of the percentage); -1 = 4 significant
  bool higher_is_better = false;                          // for bold_best
  std::function<double(const TrialRecord&)> value;        // mean: the per-trial value (NaN = none)
  std::function<double(const TrialRecord&)> denominator;  // ratio_of_sums only
};

/// Every metric, in a fixed order.
const std::vector<MetricInfo>& metric_catalogue();
/// Nullptr when `id` is not a metric.
const MetricInfo* find_metric(const std::string& id);
/// "success, candidates_drawn, ..." (for error messages).
std::string metric_names();

/// One aggregated table cell.
struct MetricValue {
  bool has_value = false;
  double value = kNotMeasured;  // rate/fraction (0..1) or mean in the metric's unit
  int n = 0;           // trials (success_rate, mean: trials that measured it) or denominator sum
  double count = 0.0;  // successes (success_rate) or numerator sum (ratio_of_sums)
  double ci_low = kNotMeasured;  // 95 % Wilson interval (success_rate only), 0..1
  double ci_high = kNotMeasured;
};

MetricValue aggregate_metric(const MetricInfo& metric,
                             const std::vector<const TrialRecord*>& trials);

}  // namespace gv2r::exp
