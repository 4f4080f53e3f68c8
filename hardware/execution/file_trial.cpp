#include "hardware/execution/file_trial.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>

#include "core/common/error.hpp"
#include "core/common/statistics.hpp"
#include "core/io/json_file.hpp"
#include "core/pipeline/accept_all_screen.hpp"
#include "core/pipeline/directory_candidate_source.hpp"
#include "core/pipeline/verdict_file_screen.hpp"
#include "hardware/execution/execution_video.hpp"
#include "hardware/execution/failed_trial.hpp"

namespace gv2r::hw {

std::optional<double> median_depth_change_m(const cv::Mat& depth_a_m, const cv::Mat& depth_b_m,
                                            const cv::Mat& mask) {
  CV_Assert(depth_a_m.type() == CV_32F && depth_b_m.type() == CV_32F);
  CV_Assert(depth_a_m.size() == depth_b_m.size() && mask.size() == depth_a_m.size());
  std::vector<float> changes;
  for (int v = 0; v < mask.rows; ++v)
    for (int u = 0; u < mask.cols; ++u) {
      const float a = depth_a_m.at<float>(v, u), b = depth_b_m.at<float>(v, u);
      if (mask.at<uint8_t>(v, u) && a > 0.0f && b > 0.0f && std::isfinite(a) && std::isfinite(b))
        changes.push_back(std::fabs(a - b));
    }
  if (changes.size() < 100) return std::nullopt;
  return core::median(changes, core::EvenMedian::upper);
}

namespace {

// The trial itself; run_file_trial records its failure when it throws.
FileTrialOutcome run_trial_on_files(Backend& backend, const FileTrialRequest& request,
                                    core::MotionEstimator& estimator,
                                    const core::KinematicChain& chain,
                                    const core::GripperModel& gripper, const core::Config& config) {
  core::require_input(!request.scene_dir.empty(), "--scene: the first observation is required");
  core::require_input(!request.candidates_dir.empty(), "--candidates: a directory is required");
  core::SceneBundle scene = core::read_scene_bundle(request.scene_dir);
  core::DirectoryCandidateSource candidates(request.candidates_dir, request.mono_depth_dir);
  std::unique_ptr<core::SemanticScreen> screen;
  if (request.verdicts_dir.empty())
    screen = std::make_unique<core::AcceptAllScreen>();
  else
    screen = std::make_unique<core::VerdictFileScreen>(request.verdicts_dir);

  // O0 must still describe the scene: same camera size, the object where it was.
  const core::Intrinsics live = backend.camera->intrinsics();
  core::require_input(
      live.width == scene.intrinsics.width && live.height == scene.intrinsics.height,
      "--scene " + request.scene_dir.string() + ": the bundle is " +
          std::to_string(scene.intrinsics.width) + "x" + std::to_string(scene.intrinsics.height) +
          ", the camera gives " + std::to_string(live.width) + "x" + std::to_string(live.height));
  const RgbdFrame now = backend.camera->capture();
  const std::optional<double> change =
      median_depth_change_m(now.depth_m, scene.depth_m, scene.object_mask());
  core::require_input(change.has_value(),
                      "--scene " + request.scene_dir.string() +
                          ": the live camera sees no valid depth on the object mask");
  core::require_input(*change <= request.max_scene_change_m,
                      "--scene " + request.scene_dir.string() + ": the scene changed since O0 " +
                          "(median depth change on the object " + std::to_string(1000.0 * *change) +
                          " mm)");
  // The calibration in force is the camera's (hand-eye file), not whatever the bundle says.
  scene.T_base_camera = backend.camera->T_base_camera();
  if (scene.task.empty()) scene.task = request.setup.task;

  std::optional<ExecutionVideo> video;
  TrialInterfaces in;
  in.backend = &backend;
  in.snapshot = [scene] { return scene; };
  in.candidates = &candidates;
  in.screen = screen.get();
  in.estimator = &estimator;
  if (request.write_execution_video && !request.setup.out_dir.empty()) {
    video.emplace(request.setup.out_dir / "execution.mp4",
                  1.0 / config.get<double>("depth_compensation.measure_period_s"));
    in.observers.push_back(&*video);
  }
  FileTrialOutcome outcome;
  outcome.result = run_trial(in, chain, gripper, config, request.setup);
  outcome.trial_json =
      trial_to_json(outcome.result, request.setup, config, nlohmann::json::object());
  if (!request.setup.out_dir.empty())
    core::write_json_file(request.setup.out_dir / "trial.json", outcome.trial_json);
  return outcome;
}

}  // namespace

FileTrialOutcome run_file_trial(Backend& backend, const FileTrialRequest& request,
                                core::MotionEstimator& estimator, const core::KinematicChain& chain,
                                const core::GripperModel& gripper, const core::Config& config) {
  return with_failed_trial_record(request.setup.out_dir, request.setup, [&] {
    return run_trial_on_files(backend, request, estimator, chain, gripper, config);
  });
}

}  // namespace gv2r::hw
