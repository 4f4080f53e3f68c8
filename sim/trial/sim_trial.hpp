#pragma once
// One trial in the digital twin: builds the sim-specific pieces around the backend-agnostic
// hw::run_trial (hardware/execution/trial_runner.hpp) and evaluates what the trial wrote
// against the twin's ground truth.
//
//   sim-specific inputs   the twin behind the "sim" backend; candidates from the generated-
//                         video stand-in (sim/videogen) or from a directory of real videos;
//                         the semantic screen ORACLE over the stand-in's ground truth (or none)
//   sim-specific outputs  the task check from the physics state; motion error (recovered vs
//                         the candidate's true motion) and execution error on the true state
//
// The pipeline part (run_trial) gets only interfaces: camera/arm/gripper, the first
// observation, candidate files, the screen verdicts. The twin is held here, for the task
// check and the evaluation observers, never handed to the pipeline.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "core/config/config.hpp"
#include "core/kinematics/gripper_model.hpp"
#include "core/kinematics/kinematic_chain.hpp"
#include "core/pipeline/motion_estimator.hpp"
#include "hardware/execution/trial_runner.hpp"

namespace gv2r::sim {

class CandidateCache;

struct SimTrialRequest {
  std::string task;                     ///< pouring | lifting | delivery | sweeping
  std::string method = "genvid2robot";  ///< recorded in trial.json
  std::uint64_t seed = 0;               ///< scene (layout, noise, residual) and candidate seed
  std::string perturb = "fixed";        ///< fixed | mild | moderate
  std::filesystem::path out_dir;        ///< trial.json, observation/, candidates, videos
  /// Real candidate videos instead of the stand-in (docs/architecture.md "Candidates"); then the
  /// screen is none and no motion error can be measured.
  std::filesystem::path candidates_dir;
  bool write_execution_video = true;  ///< out_dir/execution.mp4 and execution_witness.mp4
  /// The stand-in's candidates shared with other trials that judge the same ones (the variants
  /// of one experiment trial): called once with candidate_cache_key(config, task, perturb,
  /// seed) and returns the cache of that key, whose folder then replaces out_dir/videogen.
  /// Empty = render privately into out_dir/videogen (`genvid2robot run`).
  std::function<std::shared_ptr<CandidateCache>(const std::string& key)> shared_candidates;
};

struct SimTrialOutcome {
  hw::TrialResult result;
  /// {"motion_error":..,"execution_error":..,"candidates":[..],"semantic_screen":{..}
  /// (sim/evaluation/screen_errors.hpp)}
  nlohmann::json evaluation;
  nlohmann::json trial_json;  ///< what was written to out_dir/trial.json
  /// Stand-in candidates this trial rendered itself and reused from the shared cache (both 0
  /// for real candidate videos).
  int candidates_rendered = 0;
  int candidates_reused = 0;
};

/// Runs one trial against a fresh twin. Throws core::InputError for bad requests or config.
SimTrialOutcome run_sim_trial(const SimTrialRequest& request, const core::Config& config,
                              core::MotionEstimator& estimator, const core::KinematicChain& chain,
                              const core::GripperModel& gripper);

}  // namespace gv2r::sim
