#include "experiments/baselines/baseline_run.hpp"

#include "core/common/error.hpp"
#include "core/io/json_file.hpp"
#include "core/verify/candidate_statistics.hpp"

namespace gv2r::exp {

void select_first_processable(const std::vector<core::CandidateVideo>& batch,
                              const ProcessCandidate& process, core::VerifyRun& run) {
  for (const auto& candidate : batch) {
    if (run.result.selected) {
      run.result.candidates.push_back(rejected_candidate(
          candidate.name, "not evaluated: " + *run.result.selected + " was selected before it"));
      continue;
    }
    CandidateOutcome outcome = process(candidate, run.timings);
    outcome.result.name = candidate.name;
    outcome.result.accepted = !outcome.motion.empty();
    if (outcome.result.accepted) {
      outcome.result.reject_reason.reset();
      run.result.selected = candidate.name;
      run.result.motion = std::move(outcome.motion);
    } else if (!outcome.result.reject_reason) {
      outcome.result.reject_reason = "no motion could be estimated";
    }
    run.result.candidates.push_back(std::move(outcome.result));
  }
}

core::CandidateResult summarise_candidate(const std::string& name,
                                          std::vector<core::FrameEstimate> frames) {
  core::CandidateResult result;
  result.name = name;
  const core::CandidateStatistics stats = core::compute_statistics(frames);
  result.e_mean = stats.e_mean;
  result.e_max = stats.e_max;
  result.r_valid = stats.r_valid;
  result.L_invalid = stats.L_invalid;
  result.frames = std::move(frames);
  return result;
}

core::CandidateResult rejected_candidate(const std::string& name, const std::string& reason) {
  core::CandidateResult result;
  result.name = name;
  result.reject_reason = reason;
  return result;
}

cv::Size camera_size(const core::SceneBundle& observation) {
  return cv::Size(observation.rgb.cols, observation.rgb.rows);
}

Eigen::Vector3d mean_p_camera(const core::AnchorSet& points) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& point : points) mean += point.p_camera;
  return mean / static_cast<double>(points.size());
}

core::VideoSource open_candidate_video(const core::CandidateVideo& candidate,
                                       const core::SceneBundle& observation,
                                       const core::TrackingParams& tracking) {
  return core::VideoSource(candidate.video, camera_size(observation), tracking.fit_mode,
                           tracking.aspect_tolerance);
}

core::TrackingParams baseline_tracking_params(const core::Config& config,
                                              const core::VerifyRunOptions& options) {
  core::TrackingParams params = core::TrackingParams::from_config(config);
  if (!options.tracks_dir.empty()) {
    params.tracker = core::TrackerKind::external;
    params.external_tracks_dir = options.tracks_dir;
  }
  return params;
}

void require_mono_depth(const std::vector<core::CandidateVideo>& batch, const std::string& method) {
  for (const auto& candidate : batch)
    core::require_input(
        !candidate.mono_depth.empty(),
        method + ": candidate '" + candidate.name + "' has no estimated depth video (mono_depth)");
}

void write_baseline_diagnostics(const core::VerifyRunOptions& options, const core::VerifyRun& run,
                                const core::Config& config) {
  if (options.out_dir.empty()) return;
  std::filesystem::create_directories(options.out_dir);
  core::write_anchors_json(options.out_dir / "anchors.json", run.result.anchors);
  core::write_json_file(options.out_dir / "result.json", core::to_json(run.result));
  config.write_resolved(options.out_dir);
}

}  // namespace gv2r::exp
