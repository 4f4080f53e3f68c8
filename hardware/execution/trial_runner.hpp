#pragma once
// One trial of the whole pipeline against a backend (docs/architecture.md "Data flow"):
//   snapshot O0 -> [draw candidates -> semantic screen -> Phases 1-3 motion estimate]* until one
//   is selected or the budget is spent -> Phase 4 plan (grasp, induction, IK, smoothing) ->
//   execution with bounded depth compensation (executor.hpp) -> task check.
// It is the same for every backend and method: the backend, the candidate source, the
// screen, the motion estimator and the task check are interfaces given by the caller. Nothing
// here can read a simulator's state; evaluation against ground truth happens outside, from
// what the trial wrote (trial.json) and from observers.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/config/config.hpp"
#include "core/io/scene_bundle.hpp"
#include "core/kinematics/gripper_model.hpp"
#include "core/kinematics/kinematic_chain.hpp"
#include "core/pipeline/candidate_source.hpp"
#include "core/pipeline/motion_estimator.hpp"
#include "core/pipeline/plan.hpp"
#include "core/pipeline/semantic_screen.hpp"
#include "core/pipeline/trial_failure.hpp"
#include "hardware/backend.hpp"
#include "hardware/execution/executor.hpp"

namespace gv2r::hw {

/// What the task check (simulation: physics state; real: none) says after execution.
struct TaskCheckResult {
  bool success = false;
  std::string summary;
  nlohmann::json metrics;
};
/// nullopt = no automatic check available (real hardware without one).
using TaskCheck = std::function<std::optional<TaskCheckResult>()>;

/// The first observation O0 (rgb, depth, intrinsics, calibrated T_base_camera, part masks).
using Snapshot = std::function<core::SceneBundle()>;

struct TrialSetup {
  std::string task;
  std::string method = "genvid2robot";
  std::uint64_t seed = 0;         ///< recorded in trial.json
  std::string perturb = "fixed";  ///< recorded in trial.json
  std::filesystem::path out_dir;  ///< empty = write nothing
  int candidates_per_batch = 1;   ///< candidates drawn at a time (run.candidates_per_batch)
  int candidate_budget = 15;      ///< at most this many drawn (run.candidate_budget)
  bool write_overlays = false;    ///< verification overlay videos (run.write_overlays)
  /// false = dry run: the execution of a feasible plan is rehearsed on a backend that is itself
  /// in dry run (it checks and logs every motion command and sends none; the real backend
  /// without execute=true), then the trial ends as failure "not_run": nothing moved.
  bool execute = true;
  /// Reads run.candidates_per_batch, run.candidate_budget, run.write_overlays.
  static TrialSetup from_config(const core::Config& config);
  bool operator==(const TrialSetup&) const = default;
};

struct TrialInterfaces {
  Backend* backend = nullptr;
  Snapshot snapshot;
  core::CandidateSource* candidates = nullptr;
  core::SemanticScreen* screen = nullptr;
  core::MotionEstimator* estimator = nullptr;
  TaskCheck task_check;                       ///< may be empty (= nullopt)
  std::vector<ExecutionObserver*> observers;  ///< e.g. the execution video, evaluation recorders
};

struct ScreenRecord {
  std::string name;
  bool pass = true;
  std::string reason;
};

struct TrialTimings {  ///< wall-clock seconds per module (the paper's runtime table rows)
  double snapshot_s = 0, video_s = 0, anchors_s = 0, tracking_s = 0, pnp_s = 0, grasp_s = 0,
         ik_s = 0, execution_s = 0, total_s = 0;
};

struct TrialResult {
  bool success = false;
  /// none exactly when success; error for a backend fault during execution.
  core::TrialFailure failure = core::TrialFailure::none;
  std::string failure_detail;
  /// The last stage the trial entered (core/common/stage_log.hpp): snapshot, videogen, screen,
  /// anchors, tracking, verification, selection, plan, execution, task_check.
  std::string stage;
  core::SceneBundle observation;
  int candidates_drawn = 0;
  std::vector<ScreenRecord> screened;            ///< every drawn candidate's verdict
  std::vector<core::CandidateResult> estimated;  ///< every screened-in candidate's statistics
  core::VerificationResult verification;         ///< the batch that selected (or the last one)
  std::optional<core::Plan> plan;
  std::optional<ExecutionResult> execution;
  std::optional<TaskCheckResult> task_check;
  TrialTimings timings;
};

/// Runs one trial. Throws InputError for bad configuration or inputs (before anything moves)
/// and when an interface is missing.
TrialResult run_trial(const TrialInterfaces& interfaces, const core::KinematicChain& chain,
                      const core::GripperModel& gripper, const core::Config& config,
                      const TrialSetup& setup);

/// trial.json (docs/architecture.md "trial.json") plus per-candidate verdicts and statistics, the
/// plan summary and the execution log summary; `evaluation` (ground-truth comparison, from outside
/// the pipeline; null when none) is merged in as "motion_error", "execution_error" fields.
nlohmann::json trial_to_json(const TrialResult& result, const TrialSetup& setup,
                             const core::Config& config, const nlohmann::json& evaluation);

}  // namespace gv2r::hw
