#pragma once
// A trial whose Phase-2 inputs come from files, as with real models and a real robot:
//   --scene       the first observation O0 as a scene bundle (rgb, depth, camera.json, the
//                 part masks from SAM, task.json with the instruction), taken before the video
//                 model ran; the live camera must still see the same scene (checked)
//   --candidates  the image-to-video model's outputs (docs/architecture.md "Candidates")
//   --verdicts    optional: the VLM's verdict files <name>.screen.json (else every candidate
//                 passes the semantic screen)
// Everything else is the backend-agnostic run_trial (trial_runner.hpp). No task check exists
// on real hardware: success means the execution completed.

#include <filesystem>
#include <nlohmann/json.hpp>

#include "hardware/execution/trial_runner.hpp"

namespace gv2r::hw {

struct FileTrialRequest {
  TrialSetup setup;                      ///< task, method, out_dir, batch/budget
  std::filesystem::path scene_dir;       ///< O0 bundle
  std::filesystem::path candidates_dir;  ///< videos
  std::filesystem::path mono_depth_dir;  ///< optional: <name>/NNNN.png estimated depth (baselines)
  std::filesystem::path verdicts_dir;    ///< optional VLM verdicts
  bool write_execution_video = true;     ///< out_dir/execution.mp4
  /// Largest median |live depth - O0 depth| over the object mask before anything moves; the
  /// scene must not have changed since O0 was taken.
  double max_scene_change_m = 0.01;
};

struct FileTrialOutcome {
  TrialResult result;
  nlohmann::json trial_json;  ///< written to out_dir/trial.json
};

/// Throws core::InputError for bad files, a camera that disagrees with the bundle (size) or a
/// scene that changed since O0.
FileTrialOutcome run_file_trial(Backend& backend, const FileTrialRequest& request,
                                core::MotionEstimator& estimator, const core::KinematicChain& chain,
                                const core::GripperModel& gripper, const core::Config& config);

/// Median |a - b| over the pixels of `mask` valid in both depth images (metres; the upper
/// middle value for an even count); nullopt when fewer than 100 such pixels exist.
std::optional<double> median_depth_change_m(const cv::Mat& depth_a_m, const cv::Mat& depth_b_m,
                                            const cv::Mat& mask);

}  // namespace gv2r::hw
