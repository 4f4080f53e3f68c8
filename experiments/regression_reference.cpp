#include "experiments/regression_reference.hpp"

#include <cmath>
#include <cstdio>
#include <map>

#include "core/common/build_commit.hpp"
#include "core/common/error.hpp"
#include "experiments/metrics.hpp"

namespace gv2r::exp {
namespace {

constexpr double kStandardErrors = 3.0;
constexpr double kRelativeFloor = 1e-6;

struct Spread {
  double mean = 0.0, std = 0.0;
  int n = 0;
};

// Mean and sample standard deviation of the finite values.
Spread spread_of(const std::vector<double>& values) {
  Spread s;
  for (const double v : values)
    if (std::isfinite(v)) s.mean += v, ++s.n;
  if (s.n == 0) return s;
  s.mean /= s.n;
  double sum = 0.0;
  for (const double v : values)
    if (std::isfinite(v)) sum += (v - s.mean) * (v - s.mean);
  s.std = s.n > 1 ? std::sqrt(sum / (s.n - 1)) : 0.0;
  return s;
}

std::string outcome_of(const TrialRecord& r) {
  return r.success ? std::string("success") : std::string(core::to_string(r.failure));
}

std::string trial_name(const std::string& variant, const std::string& task,
                       const std::string& perturb, int trial, std::uint64_t seed) {
  return TrialId{variant, task, perturb, trial}.to_string() + " (seed " + std::to_string(seed) +
         ")";
}

// Per variant, the values of each statistic over its trials.
std::map<std::string, std::map<std::string, std::vector<double>>> values_by_variant(
    const std::vector<TrialRecord>& records) {
  std::map<std::string, std::map<std::string, std::vector<double>>> out;
  for (const std::string& id : reference_statistics()) {
    const MetricInfo* metric = find_metric(id);
    for (const TrialRecord& r : records) out[r.variant][id].push_back(metric->value(r));
  }
  return out;
}

void compare_outcomes(const nlohmann::json& reference, const std::vector<TrialRecord>& records,
                      std::vector<std::string>& problems) {
  std::map<std::string, std::string> expected;
  for (const auto& t : reference.at("trials"))
    expected[trial_name(t.at("variant"), t.at("task"), t.at("perturb"), t.at("trial"),
                        t.at("seed"))] = t.at("outcome").get<std::string>();
  for (const TrialRecord& r : records) {
    const std::string name = trial_name(r.variant, r.task, r.perturb, r.trial_index, r.seed);
    const auto it = expected.find(name);
    if (it == expected.end()) {
      problems.push_back(name + ": not in the reference");
      continue;
    }
    if (it->second != outcome_of(r))
      problems.push_back(name + ": outcome " + outcome_of(r) + ", reference " + it->second);
    expected.erase(it);
  }
  for (const auto& [name, outcome] : expected)
    problems.push_back(name + ": in the reference (" + outcome + ") but did not run");
}

std::string describe_shift(const std::string& variant, const std::string& id, const Spread& now,
                           const Spread& ref, double tolerance) {
  char text[240];
  std::snprintf(text, sizeof(text),
                "%s %s: mean %.6g over %d trials, reference %.6g over %d trials (tolerance "
                "%.3g: %.0f standard errors of the reference's trials)",
                variant.c_str(), id.c_str(), now.mean, now.n, ref.mean, ref.n, tolerance,
                kStandardErrors);
  return text;
}

void compare_statistics(const nlohmann::json& reference, const std::vector<TrialRecord>& records,
                        std::vector<std::string>& problems) {
  const nlohmann::json& statistics = reference.at("statistics");
  for (const auto& [variant, by_id] : values_by_variant(records)) {
    if (!statistics.contains(variant)) continue;  // its trials are reported above
    for (const auto& [id, values] : by_id) {
      const nlohmann::json& r = statistics.at(variant).at(id);
      const Spread now = spread_of(values);
      Spread ref;
      ref.n = r.at("n").get<int>();
      if (ref.n > 0) ref.mean = r.at("mean").get<double>(), ref.std = r.at("std").get<double>();
      const double tolerance = std::max(kStandardErrors * ref.std / std::sqrt(std::max(1, ref.n)),
                                        kRelativeFloor * std::abs(ref.mean) + 1e-12);
      if (now.n != ref.n || (now.n > 0 && std::abs(now.mean - ref.mean) > tolerance))
        problems.push_back(describe_shift(variant, id, now, ref, tolerance));
    }
  }
}

}  // namespace

const std::vector<std::string>& reference_statistics() {
  static const std::vector<std::string> ids = {
      "candidates_drawn",   "reprojection_error_px", "anchor_survival",           "valid_pnp_rate",
      "rotation_error_deg", "translation_error_mm",  "depth_error_compensated_mm"};
  return ids;
}

nlohmann::json make_reference(const std::string& experiment,
                              const std::vector<TrialRecord>& records) {
  nlohmann::json trials = nlohmann::json::array();
  for (const TrialRecord& r : records)
    trials.push_back({{"variant", r.variant},
                      {"task", r.task},
                      {"perturb", r.perturb},
                      {"trial", r.trial_index},
                      {"seed", r.seed},
                      {"outcome", outcome_of(r)}});
  nlohmann::json statistics = nlohmann::json::object();
  for (const auto& [variant, by_id] : values_by_variant(records))
    for (const auto& [id, values] : by_id) {
      const Spread s = spread_of(values);
      statistics[variant][id] = s.n > 0
                                    ? nlohmann::json{{"mean", s.mean}, {"std", s.std}, {"n", s.n}}
                                    : nlohmann::json{{"n", 0}};
    }
  return {{"experiment", experiment},
          {"commit", std::string(core::build_commit())},
          {"trials", trials},
          {"statistics", statistics}};
}

std::vector<std::string> compare_with_reference(const nlohmann::json& reference,
                                                const std::vector<TrialRecord>& records) {
  std::vector<std::string> problems;
  try {
    compare_outcomes(reference, records, problems);
    compare_statistics(reference, records, problems);
  } catch (const nlohmann::json::exception& e) {
    throw core::InputError(std::string("regression reference: malformed (") + e.what() + ")");
  }
  return problems;
}

}  // namespace gv2r::exp
