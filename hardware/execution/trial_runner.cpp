#include "hardware/execution/trial_runner.hpp"

#include <chrono>
#include <cmath>

#include "core/common/error.hpp"
#include "core/common/log.hpp"
#include "core/common/stage_log.hpp"
#include "core/common/stopwatch.hpp"
#include "core/io/json_file.hpp"
#include "hardware/execution/execution_record.hpp"
#include "hardware/execution/trial_log.hpp"

namespace gv2r::hw {
namespace fs = std::filesystem;

namespace {

using Clock = core::SteadyClock;
using core::seconds_since;

nlohmann::json optional_string(const std::optional<std::string>& s) {
  return s ? nlohmann::json(*s) : nlohmann::json(nullptr);
}

// Rejections for want of valid frames are the paper's "excessive keypoint loss"; any other
// reason (reprojection error, no valid frame at all is also loss) is "no accepted candidate".
bool lost_keypoints(const core::CandidateResult& c) {
  if (!c.reject_reason) return false;
  const std::string& r = *c.reject_reason;
  const bool frames = r.find("r_valid") != std::string::npos ||
                      r.find("L_invalid") != std::string::npos ||
                      r.find("valid frame") != std::string::npos;
  const bool error = r.find("e_mean") != std::string::npos || r.find("e_max") != std::string::npos;
  return frames && !error;
}

class FanOut final : public ExecutionObserver {
 public:
  explicit FanOut(const std::vector<ExecutionObserver*>& observers) : observers_(observers) {}
  void on_frame(const RgbdFrame& frame) override {
    for (auto* o : observers_)
      if (o) o->on_frame(frame);
  }
  void on_sample(const ExecutionSample& sample) override {
    for (auto* o : observers_)
      if (o) o->on_sample(sample);
  }

 private:
  const std::vector<ExecutionObserver*>& observers_;
};

}  // namespace

TrialSetup TrialSetup::from_config(const core::Config& config) {
  TrialSetup s;
  s.candidates_per_batch = config.get<int>("run.candidates_per_batch");
  s.candidate_budget = config.get<int>("run.candidate_budget");
  s.write_overlays = config.get<bool>("run.write_overlays");
  core::require_input(s.candidates_per_batch >= 1, "config: run.candidates_per_batch must be >= 1");
  core::require_input(s.candidate_budget >= 1, "config: run.candidate_budget must be >= 1");
  return s;
}

TrialResult run_trial(const TrialInterfaces& in, const core::KinematicChain& chain,
                      const core::GripperModel& gripper, const core::Config& config,
                      const TrialSetup& setup) {
  core::require_input(in.backend && in.snapshot && in.candidates && in.screen && in.estimator,
                      "run: a backend, a snapshot, a candidate source, a semantic screen and a "
                      "motion estimator are all required");
  core::require_input(setup.candidates_per_batch >= 1 && setup.candidate_budget >= 1,
                      "run: candidates per batch and the candidate budget must be >= 1");
  // Validate everything configurable before anything moves.
  const ExecutionOptions execution_options = ExecutionOptions::from_config(config, setup.task);

  const auto start = Clock::now();
  TrialResult trial;
  const bool write = !setup.out_dir.empty();
  if (write) fs::create_directories(setup.out_dir);

  auto t0 = Clock::now();
  {
    core::StageLog stage("snapshot");
    trial.observation = in.snapshot();
    trial.timings.snapshot_s = seconds_since(t0);
    if (write) core::write_scene_bundle(setup.out_dir / "observation", trial.observation);
    stage.done(snapshot_summary(trial.observation));
  }
  const std::string instruction = trial.observation.instruction;

  // Stage 1-2: draw, screen and estimate until a candidate is selected or the budget is spent.
  bool selected = false;
  int batch_index = 0;
  while (!selected && trial.candidates_drawn < setup.candidate_budget) {
    const int count =
        std::min(setup.candidates_per_batch, setup.candidate_budget - trial.candidates_drawn);
    t0 = Clock::now();
    core::StageLog video_stage("videogen",
                               draw_label(count, trial.candidates_drawn, setup.candidate_budget));
    const std::vector<core::CandidateVideo> drawn = in.candidates->draw(static_cast<size_t>(count));
    trial.timings.video_s += seconds_since(t0);
    video_stage.done(std::to_string(drawn.size()) + " drawn");
    if (drawn.empty()) break;  // the source is exhausted
    trial.candidates_drawn += static_cast<int>(drawn.size());
    std::vector<core::CandidateVideo> batch;
    core::set_current_stage("screen");
    for (const core::CandidateVideo& c : drawn) {
      const core::ScreenVerdict verdict = in.screen->screen(c, instruction);
      trial.screened.push_back({c.name, verdict.pass, verdict.reason});
      log_screen_verdict(c.name, verdict);
      if (verdict.pass) batch.push_back(c);
    }
    if (batch.empty()) continue;
    core::VerifyRunOptions options;
    if (write) options.out_dir = setup.out_dir / "verify" / ("batch" + std::to_string(batch_index));
    options.write_overlays = setup.write_overlays;
    core::StageLog estimate_stage("estimate", "batch " + std::to_string(batch_index) + ": " +
                                                  std::to_string(batch.size()) + " candidates");
    ++batch_index;
    core::VerifyRun run = in.estimator->estimate(trial.observation, batch, config, options);
    estimate_stage.done(run.result.selected ? "selected " + *run.result.selected : "none accepted");
    trial.timings.anchors_s += run.timings.anchors_s;
    trial.timings.tracking_s += run.timings.tracking_s;
    trial.timings.pnp_s += run.timings.pnp_s;
    for (const core::CandidateResult& c : run.result.candidates) trial.estimated.push_back(c);
    selected = run.result.selected.has_value();
    trial.verification = std::move(run.result);
  }

  if (!selected) {
    bool all_lost = !trial.estimated.empty();
    for (const auto& c : trial.estimated) all_lost = all_lost && lost_keypoints(c);
    trial.failure = all_lost ? "keypoint_loss" : "no_accepted_candidate";
    trial.failure_detail = trial.estimated.empty()
                               ? "the semantic screen rejected every one of the " +
                                     std::to_string(trial.candidates_drawn) + " candidates drawn"
                               : "none of the " + std::to_string(trial.candidates_drawn) +
                                     " candidates drawn passed verification";
    trial.stage = core::current_stage();
    trial.timings.total_s = seconds_since(start);
    return trial;
  }

  // Stage 3: grasp, induction, IK feasibility, smoothing.
  {
    core::StageLog stage("plan", "(grasp, TCP induction, IK, smoothing)");
    trial.plan = core::make_plan(trial.observation, trial.verification, config, chain, gripper);
    trial.timings.grasp_s = trial.plan->timings.grasp_s;
    trial.timings.ik_s = trial.plan->timings.ik_s;
    if (write) core::write_plan(setup.out_dir, *trial.plan, config);
    stage.done(plan_summary(*trial.plan));
  }
  if (!trial.plan->feasible) {
    const std::string why = trial.plan->failure.value_or("workspace_limit");
    trial.failure = why == "no_grasp" ? "grasp_failure" : "workspace_limit";
    trial.failure_detail = why == "no_grasp" ? "no mask-valid grasp candidate"
                                             : "the induced trajectory is not IK-feasible";
    trial.stage = core::current_stage();
    trial.timings.total_s = seconds_since(start);
    return trial;
  }

  // Phase 5: execution over the interface. In a dry run (setup.execute false) the backend
  // checks and logs every motion command without sending it: the execution is rehearsed.
  t0 = Clock::now();
  FanOut fan_out(in.observers);
  {
    core::StageLog stage("execution", setup.execute ? "" : "(dry run)");
    trial.execution = execute_plan(*in.backend, chain, *trial.plan, trial.verification.anchors,
                                   trial.observation.rgb, execution_options, &fan_out);
    stage.done(execution_summary(*trial.execution));
  }
  trial.timings.execution_s = seconds_since(t0);
  if (trial.execution->failure) {
    const bool fault = *trial.execution->failure == "backend_fault";
    trial.failure = fault ? "error" : *trial.execution->failure;
    trial.failure_detail = trial.execution->failure_detail;
  }

  if (!setup.execute) {
    if (!trial.failure) {
      trial.failure = "not_run";
      trial.failure_detail =
          "dry run: every motion command was checked and logged, none was sent; nothing moved";
    }
    trial.stage = core::current_stage();
    trial.timings.total_s = seconds_since(start);
    return trial;
  }

  // Task check (simulation: physics state; none on real hardware).
  if (in.task_check) {
    core::StageLog stage("task_check");
    trial.task_check = in.task_check();
    stage.done(trial.task_check ? (trial.task_check->success ? "achieved: " : "not achieved: ") +
                                      trial.task_check->summary
                                : "none available");
  }
  if (!trial.failure) {
    if (trial.task_check && !trial.task_check->success) {
      trial.failure = "task_not_achieved";
      trial.failure_detail = trial.task_check->summary;
    }
  }
  trial.success = !trial.failure.has_value();
  trial.stage = core::current_stage();
  trial.timings.total_s = seconds_since(start);
  return trial;
}

nlohmann::json trial_to_json(const TrialResult& trial, const TrialSetup& setup,
                             const core::Config& config, const nlohmann::json& evaluation) {
  nlohmann::json j;
  j["task"] = setup.task;
  j["method"] = setup.method;
  j["seed"] = setup.seed;
  j["perturb"] = setup.perturb;
  j["success"] = trial.success;
  j["failure"] = optional_string(trial.failure);
  j["failure_detail"] = trial.failure_detail;
  j["stage"] = trial.stage;
  j["candidates_drawn"] = trial.candidates_drawn;
  j["selected"] = optional_string(trial.verification.selected);
  nlohmann::json candidates = nlohmann::json::array();
  for (const ScreenRecord& s : trial.screened) {
    nlohmann::json c = {{"name", s.name}, {"screen_pass", s.pass}, {"screen_reason", s.reason}};
    for (const core::CandidateResult& e : trial.estimated)
      if (e.name == s.name) {
        c["accepted"] = e.accepted;
        c["reject_reason"] = optional_string(e.reject_reason);
        c["e_mean"] = e.e_mean;
        c["e_max"] = e.e_max;
        c["r_valid"] = e.r_valid;
        c["L_invalid"] = e.L_invalid;
        c["score"] = e.score;
      }
    candidates.push_back(c);
  }
  j["candidates"] = candidates;
  j["motion_error"] =
      evaluation.contains("motion_error") ? evaluation["motion_error"] : nlohmann::json(nullptr);
  nlohmann::json execution_error = nullptr;
  if (trial.execution) {
    const ExecutionResult& e = *trial.execution;
    execution_error = {{"compensated", config.get<bool>("depth_compensation.enabled")},
                       {"camera_depth_error_rms_mm", 1000.0 * e.depth_error_rms_m},
                       {"measured_samples", e.measured_samples},
                       {"max_correction_mm", 1000.0 * e.max_correction_m},
                       {"depth_axis_mm", 1000.0 * e.depth_error_rms_m},
                       {"source", "camera"}};
    if (evaluation.contains("execution_error"))
      for (const auto& [key, value] : evaluation["execution_error"].items())
        execution_error[key] = value;
  }
  j["execution_error"] = execution_error;
  j["task_check"] = trial.task_check ? nlohmann::json{{"success", trial.task_check->success},
                                                      {"summary", trial.task_check->summary},
                                                      {"metrics", trial.task_check->metrics}}
                                     : nlohmann::json(nullptr);
  const TrialTimings& t = trial.timings;
  j["timings_s"] = {{"snapshot", t.snapshot_s},
                    {"video", t.video_s},
                    {"anchors", t.anchors_s},
                    {"tracking", t.tracking_s},
                    {"pnp", t.pnp_s},
                    {"grasp", t.grasp_s},
                    {"ik", t.ik_s},
                    {"execution", t.execution_s},
                    {"total", t.total_s}};
  if (trial.execution)
    j["execution"] = execution_to_json(
        *trial.execution, trial.plan ? trial.plan->joint_names : std::vector<std::string>{});
  for (const auto& [key, value] : evaluation.items())
    if (key != "motion_error" && key != "execution_error") j["evaluation"][key] = value;
  j["config"] = config.to_json();
  return j;
}

}  // namespace gv2r::hw
