#include "hardware/execution/trial_runner.hpp"

#include <chrono>
#include <cmath>

#include "core/common/build_commit.hpp"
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

// trial.json "failure": null for a success, else the class's name.
nlohmann::json failure_json(core::TrialFailure failure) {
  if (failure == core::TrialFailure::none) return nullptr;
  return std::string(to_string(failure));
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

namespace {

// One trial's stages in order; each step fills `trial` and says whether the trial goes on.
class TrialRun {
 public:
  TrialRun(const TrialInterfaces& in, const core::KinematicChain& chain,
           const core::GripperModel& gripper, const core::Config& config, const TrialSetup& setup)
      : in_(in),
        chain_(chain),
        gripper_(gripper),
        config_(config),
        setup_(setup),
        // Validate everything configurable before anything moves.
        execution_options_(ExecutionOptions::from_config(config, setup.task)),
        write_(!setup.out_dir.empty()) {}

  TrialResult run() {
    if (write_) fs::create_directories(setup_.out_dir);
    take_snapshot();
    if (estimate_until_selected() && plan() && execute()) check_task();
    trial_.stage = core::current_stage();
    trial_.timings.total_s = seconds_since(start_);
    return std::move(trial_);
  }

 private:
  void take_snapshot() {
    const auto t0 = Clock::now();
    core::StageLog stage("snapshot");
    trial_.observation = in_.snapshot();
    trial_.timings.snapshot_s = seconds_since(t0);
    if (write_) core::write_scene_bundle(setup_.out_dir / "observation", trial_.observation);
    stage.done(snapshot_summary(trial_.observation));
  }

  // Stages videogen, screen and estimate, batch after batch, until a candidate is selected
  // or the budget is spent. False (with the failure class set) when none was selected.
  bool estimate_until_selected() {
    bool selected = false;
    for (int batch_index = 0; !selected && trial_.candidates_drawn < setup_.candidate_budget;) {
      const std::vector<core::CandidateVideo> drawn = draw_batch();
      if (drawn.empty()) break;  // the source is exhausted
      const std::vector<core::CandidateVideo> batch = screen(drawn);
      if (batch.empty()) continue;
      selected = estimate(batch, batch_index++);
    }
    if (!selected) classify_no_selection();
    return selected;
  }

  std::vector<core::CandidateVideo> draw_batch() {
    const int count =
        std::min(setup_.candidates_per_batch, setup_.candidate_budget - trial_.candidates_drawn);
    const auto t0 = Clock::now();
    core::StageLog stage("videogen",
                         draw_label(count, trial_.candidates_drawn, setup_.candidate_budget));
    std::vector<core::CandidateVideo> drawn = in_.candidates->draw(static_cast<size_t>(count));
    trial_.timings.video_s += seconds_since(t0);
    stage.done(std::to_string(drawn.size()) + " drawn");
    trial_.candidates_drawn += static_cast<int>(drawn.size());
    return drawn;
  }

  std::vector<core::CandidateVideo> screen(const std::vector<core::CandidateVideo>& drawn) {
    std::vector<core::CandidateVideo> batch;
    core::set_current_stage("screen");
    for (const core::CandidateVideo& c : drawn) {
      const core::ScreenVerdict verdict = in_.screen->screen(c, trial_.observation.instruction);
      trial_.screened.push_back({c.name, verdict.pass, verdict.reason});
      log_screen_verdict(c.name, verdict);
      if (verdict.pass) batch.push_back(c);
    }
    return batch;
  }

  bool estimate(const std::vector<core::CandidateVideo>& batch, int batch_index) {
    core::VerifyRunOptions options;
    if (write_)
      options.out_dir = setup_.out_dir / "verify" / ("batch" + std::to_string(batch_index));
    options.write_overlays = setup_.write_overlays;
    core::StageLog stage("estimate", "batch " + std::to_string(batch_index) + ": " +
                                         std::to_string(batch.size()) + " candidates");
    core::VerifyRun run = in_.estimator->estimate(trial_.observation, batch, config_, options);
    stage.done(run.result.selected ? "selected " + *run.result.selected : "none accepted");
    trial_.timings.anchors_s += run.timings.anchors_s;
    trial_.timings.tracking_s += run.timings.tracking_s;
    trial_.timings.pnp_s += run.timings.pnp_s;
    for (const core::CandidateResult& c : run.result.candidates) trial_.estimated.push_back(c);
    const bool selected = run.result.selected.has_value();
    trial_.verification = std::move(run.result);
    return selected;
  }

  void classify_no_selection() {
    bool all_lost = !trial_.estimated.empty();
    for (const auto& c : trial_.estimated) all_lost = all_lost && lost_keypoints(c);
    trial_.failure =
        all_lost ? core::TrialFailure::keypoint_loss : core::TrialFailure::no_accepted_candidate;
    trial_.failure_detail = trial_.estimated.empty()
                                ? "the semantic screen rejected every one of the " +
                                      std::to_string(trial_.candidates_drawn) + " candidates drawn"
                                : "none of the " + std::to_string(trial_.candidates_drawn) +
                                      " candidates drawn passed verification";
  }

  // Stage plan: grasp, induction, IK feasibility, smoothing. False when infeasible.
  bool plan() {
    {
      core::StageLog stage("plan", "(grasp, TCP induction, IK, smoothing)");
      trial_.plan =
          core::make_plan(trial_.observation, trial_.verification, config_, chain_, gripper_);
      trial_.timings.grasp_s = trial_.plan->timings.grasp_s;
      trial_.timings.ik_s = trial_.plan->timings.ik_s;
      if (write_) core::write_plan(setup_.out_dir, *trial_.plan, config_);
      stage.done(plan_summary(*trial_.plan));
    }
    if (trial_.plan->feasible) return true;
    const bool no_grasp = trial_.plan->failure == "no_grasp";
    trial_.failure =
        no_grasp ? core::TrialFailure::grasp_failure : core::TrialFailure::workspace_limit;
    trial_.failure_detail =
        no_grasp ? "no mask-valid grasp candidate" : "the induced trajectory is not IK-feasible";
    return false;
  }

  // Stage execution over the interface. In a dry run (setup.execute false) the backend checks
  // and logs every motion command without sending it: the execution is rehearsed, and the
  // trial ends there.
  bool execute() {
    const auto t0 = Clock::now();
    FanOut fan_out(in_.observers);
    {
      core::StageLog stage("execution", setup_.execute ? "" : "(dry run)");
      trial_.execution =
          execute_plan(*in_.backend, chain_, *trial_.plan, trial_.verification.anchors,
                       trial_.observation.rgb, execution_options_, &fan_out);
      stage.done(execution_summary(*trial_.execution));
    }
    trial_.timings.execution_s = seconds_since(t0);
    if (trial_.execution->failure != core::TrialFailure::none) {
      trial_.failure = trial_.execution->failure;
      trial_.failure_detail = trial_.execution->failure_detail;
    }
    if (setup_.execute) return true;
    if (trial_.failure == core::TrialFailure::none) {
      trial_.failure = core::TrialFailure::not_run;
      trial_.failure_detail =
          "dry run: every motion command was checked and logged, none was sent; nothing moved";
    }
    return false;
  }

  // Stage task_check (simulation: the physics state; none on real hardware).
  void check_task() {
    if (in_.task_check) {
      core::StageLog stage("task_check");
      trial_.task_check = in_.task_check();
      stage.done(trial_.task_check
                     ? (trial_.task_check->success ? "achieved: " : "not achieved: ") +
                           trial_.task_check->summary
                     : "none available");
    }
    if (trial_.failure == core::TrialFailure::none && trial_.task_check &&
        !trial_.task_check->success) {
      trial_.failure = core::TrialFailure::task_not_achieved;
      trial_.failure_detail = trial_.task_check->summary;
    }
    trial_.success = trial_.failure == core::TrialFailure::none;
  }

  const TrialInterfaces& in_;
  const core::KinematicChain& chain_;
  const core::GripperModel& gripper_;
  const core::Config& config_;
  const TrialSetup& setup_;
  const ExecutionOptions execution_options_;
  const bool write_;
  const Clock::time_point start_ = Clock::now();
  TrialResult trial_;
};

}  // namespace

TrialResult run_trial(const TrialInterfaces& in, const core::KinematicChain& chain,
                      const core::GripperModel& gripper, const core::Config& config,
                      const TrialSetup& setup) {
  core::require_input(in.backend && in.snapshot && in.candidates && in.screen && in.estimator,
                      "run: a backend, a snapshot, a candidate source, a semantic screen and a "
                      "motion estimator are all required");
  core::require_input(setup.candidates_per_batch >= 1 && setup.candidate_budget >= 1,
                      "run: candidates per batch and the candidate budget must be >= 1");
  return TrialRun(in, chain, gripper, config, setup).run();
}

nlohmann::json trial_to_json(const TrialResult& trial, const TrialSetup& setup,
                             const core::Config& config, const nlohmann::json& evaluation) {
  nlohmann::json j;
  j["task"] = setup.task;
  j["method"] = setup.method;
  j["seed"] = setup.seed;
  j["perturb"] = setup.perturb;
  j["commit"] = std::string(core::build_commit());
  j["success"] = trial.success;
  j["failure"] = failure_json(trial.failure);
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
