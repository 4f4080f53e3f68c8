#include "core/pipeline/config_check.hpp"

#include "core/anchors/anchor_sampler.hpp"
#include "core/common/error.hpp"
#include "core/config/config_schema.hpp"
#include "core/grasp/antipodal_sampler.hpp"
#include "core/grasp/grasp_scene.hpp"
#include "core/grasp/grasp_selection.hpp"
#include "core/io/video_source.hpp"
#include "core/kinematics/ik_solver.hpp"
#include "core/tracking/tracking_params.hpp"
#include "core/trajectory/depth_compensation.hpp"
#include "core/trajectory/trajectory_planner.hpp"
#include "core/verify/verify_params.hpp"

namespace gv2r::core {
namespace {

const std::vector<std::string> kDisPresets = {"ultrafast", "fast", "medium"};

std::string joined_names(const std::vector<std::string>& names) {
  std::string text;
  for (const auto& name : names) text += (text.empty() ? "" : " | ") + name;
  return text;
}

// Runs one section parser; its first InputError is that section's problem.
template <typename Parse>
void collect_range_problem(Parse parse, const Config& config, std::vector<std::string>& out) {
  try {
    parse(config);
  } catch (const InputError& e) {
    out.push_back(e.what());
  }
}

// Bounds the section parsers do not check: [low, high], or (low, high) when open.
struct Bound {
  const char* key;
  double low, high;
  bool open;
};

constexpr double kNoLimit = 1e300;
const Bound kBounds[] = {
    {"verify.eps_mean_px", 0.0, kNoLimit, true},
    {"verify.eps_max_px", 0.0, kNoLimit, true},
    {"verify.eta_valid", 0.0, 1.0, false},
    {"verify.min_inlier_ratio", 0.0, 1.0, false},
    {"verify.min_anchor_survival", 0.0, 1.0, false},
    {"verify.min_confidence", 0.0, 1.0, false},
    {"verify.warm_start_min_inlier_ratio", 0.0, 1.0, false},
    {"verify.ransac_confidence", 0.0, 1.0, true},
    {"verify.max_invalid_run", 1.0, kNoLimit, false},
    {"verify.degeneracy_min_sigma_m", 0.0, kNoLimit, false},
    {"verify.lambda_max", 0.0, kNoLimit, false},
    {"verify.lambda_valid", 0.0, kNoLimit, false},
    {"verify.lambda_smooth", 0.0, kNoLimit, false},
    {"run.candidates_per_batch", 1.0, kNoLimit, false},
    {"run.candidate_budget", 1.0, kNoLimit, false},
};

std::string bound_text(const Bound& b) {
  const auto number = [](double v) {
    std::string text = std::to_string(v);
    text.erase(text.find_last_not_of('0') + 1);
    if (text.back() == '.') text.pop_back();
    return text;
  };
  if (b.high >= kNoLimit) return std::string(b.open ? "> " : ">= ") + number(b.low);
  return std::string("in ") + (b.open ? "(" : "[") + number(b.low) + ", " + number(b.high) +
         (b.open ? ")" : "]");
}

void collect_bound_problems(const Config& config, std::vector<std::string>& out) {
  for (const Bound& b : kBounds) {
    const double v = config.get<double>(b.key);
    const bool inside = b.open ? (v > b.low && v < b.high) : (v >= b.low && v <= b.high);
    if (!inside)
      out.push_back(std::string(b.key) + ": expected a number " + bound_text(b) + ", got " +
                    flow_text(config.value_at(b.key)));
  }
}

}  // namespace

const std::vector<ConfigChoice>& config_choices() {
  static const std::vector<ConfigChoice> choices = {
      {"anchors.strategy",
       {"semantic", "random", "uniform_mask"},
       [](const std::string& s) { parse_anchor_strategy(s); }},
      {"tracking.tracker",
       {"lk", "dis", "external"},
       [](const std::string& s) { parse_tracker_kind(s); }},
      {"tracking.dis_preset", kDisPresets, {}},
      {"tracking.fit_mode",
       {"none", "resize", "crop"},
       [](const std::string& s) { parse_fit_mode(s); }},
      {"verify.ransac_solver",
       {"p3p", "opencv_epnp"},
       [](const std::string& s) { parse_ransac_solver(s); }},
      {"run.semantic_screen", {"oracle", "none"}, {}},
      {"baselines.novaflow.dis_preset", kDisPresets, {}},
  };
  return choices;
}

std::vector<std::string> config_problems(const Config& config) {
  std::vector<std::string> problems;
  for (const auto& choice : config_choices()) {
    if (!config.has(choice.key)) continue;
    const std::string value = config.get<std::string>(choice.key);
    bool accepted = false;
    for (const auto& name : choice.names) accepted = accepted || name == value;
    if (!accepted)
      problems.push_back(choice.key + ": expected one of " + joined_names(choice.names) +
                         ", got '" + value + "'");
  }
  if (!problems.empty()) return problems;  // the section parsers would repeat them
  collect_bound_problems(config, problems);
  collect_range_problem([](const Config& c) { AnchorParams::from_config(c); }, config, problems);
  collect_range_problem([](const Config& c) { TrackingParams::from_config(c); }, config, problems);
  collect_range_problem([](const Config& c) { VerifyParams::from_config(c); }, config, problems);
  collect_range_problem([](const Config& c) { IkOptions::from_config(c); }, config, problems);
  collect_range_problem([](const Config& c) { TrajectoryOptions::from_config(c); }, config,
                        problems);
  collect_range_problem([](const Config& c) { DepthCompensationParams::from_config(c); }, config,
                        problems);
  collect_range_problem([](const Config& c) { AntipodalOptions::from_config(c); }, config,
                        problems);
  collect_range_problem([](const Config& c) { GraspSceneOptions::from_config(c); }, config,
                        problems);
  collect_range_problem([](const Config& c) { GraspSelectionOptions::from_config(c); }, config,
                        problems);
  return problems;
}

void check_config(const Config& config) {
  const auto problems = config_problems(config);
  if (!problems.empty()) throw InputError(join_problems(problems));
}

}  // namespace gv2r::core
