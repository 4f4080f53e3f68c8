#include "experiments/baselines/rekep_style.hpp"

#include <cmath>

#include "core/anchors/anchor_sampler.hpp"
#include "core/tracking/track_candidate.hpp"
#include "core/verify/pnp_solver.hpp"
#include "experiments/baselines/baseline_params.hpp"
#include "experiments/baselines/baseline_run.hpp"
#include "experiments/baselines/object_trajectory.hpp"

namespace gv2r::exp {

std::vector<int> subgoal_frames(int frame_count, int intermediate_subgoals) {
  std::vector<int> frames;
  const int segments = intermediate_subgoals + 1;
  for (int i = 1; i <= segments; ++i) {
    const int t =
        static_cast<int>(std::lround(static_cast<double>(i) * (frame_count - 1) / segments));
    if (t > 0 && (frames.empty() || t > frames.back())) frames.push_back(t);
  }
  return frames;
}

core::VerifyRun RekepStyleEstimator::estimate(const core::SceneBundle& observation,
                                              const std::vector<core::CandidateVideo>& batch,
                                              const core::Config& config,
                                              const core::VerifyRunOptions& options) {
  const auto start = Clock::now();
  const RekepParams params = RekepParams::from_config(config);
  const core::TrackingParams tracking = baseline_tracking_params(config, options);
  core::VerifyRun run;
  auto t0 = Clock::now();
  // ReKep's keypoints are KMeans centres per mask: the semantic strategy, always.
  run.result.anchors =
      core::sample_semantic_anchors(observation, core::AnchorParams::from_config(config));
  run.timings.anchors_s = seconds_since(t0);
  Eigen::Vector3d object_origin = Eigen::Vector3d::Zero();
  for (const auto& keypoint : run.result.anchors) object_origin += keypoint.p_camera;
  object_origin /= static_cast<double>(run.result.anchors.size());
  const core::Intrinsics& K = observation.intrinsics;
  core::PnpOptions pnp;
  // ReKep's subgoal solver minimises the constraint costs of ALL keypoints: a least-squares
  // pose with every visible keypoint an inlier (no RANSAC consensus, which would act as a
  // rigidity gate), warm-started from the previous subgoal's pose.
  pnp.inlier_threshold_px = 1e6;
  pnp.warm_start_min_inlier_ratio = 0.0;
  const cv::Mat object_mask = observation.object_mask();

  auto process = [&](const core::CandidateVideo& candidate,
                     core::VerifyTimings& timings) -> CandidateOutcome {
    CandidateOutcome outcome;
    const auto t_track = Clock::now();
    core::VideoSource video = open_candidate_video(candidate, observation, tracking);
    const core::Tracks tracks = core::track_candidate(observation.rgb, run.result.anchors, video,
                                                      tracking, {}, object_mask);
    timings.tracking_s += seconds_since(t_track);
    const auto t_pose = Clock::now();
    std::vector<core::FrameEstimate> frames(static_cast<size_t>(tracks.frames));
    for (int t = 0; t < tracks.frames; ++t) {
      frames[static_cast<size_t>(t)].t = t;
      frames[static_cast<size_t>(t)].invalid_reason = "not a subgoal frame (interpolated)";
    }
    // Frame 0 is the observation itself: the start of the motion.
    frames[0].valid = true;
    frames[0].inliers = static_cast<int>(run.result.anchors.size());
    frames[0].invalid_reason.clear();
    std::vector<int> key_frames{0};
    std::vector<core::Pose> key_poses{core::Pose::Identity()};
    for (const int t : subgoal_frames(tracks.frames, params.intermediate_subgoals)) {
      core::FrameEstimate& estimate = frames[static_cast<size_t>(t)];
      std::vector<Eigen::Vector3d> points;
      std::vector<Eigen::Vector2d> pixels;
      for (int k = 0; k < tracks.anchors; ++k)
        if (tracks.alpha(t, k) >= tracking.min_confidence && tracks.alpha(t, k) > 0.0) {
          points.push_back(run.result.anchors[static_cast<size_t>(k)].p_camera);
          pixels.push_back(tracks.at(t, k));
        }
      if (static_cast<int>(points.size()) < params.min_keypoints) {
        estimate.invalid_reason = "subgoal frame: only " + std::to_string(points.size()) +
                                  " keypoints visible (need " +
                                  std::to_string(params.min_keypoints) + ")";
        continue;
      }
      const core::PnpSolution solution = core::solve_pnp(K, points, pixels, &key_poses.back(), pnp);
      if (!solution.ok) {
        estimate.invalid_reason = "subgoal frame: PnP found no pose";
        continue;
      }
      estimate.valid = true;
      estimate.invalid_reason.clear();
      estimate.inliers = static_cast<int>(solution.inliers.size());
      estimate.reprojection_error_px = solution.mean_inlier_error_px;
      estimate.dT_camera = solution.dT_camera;
      key_frames.push_back(t);
      key_poses.push_back(solution.dT_camera);
    }
    outcome.result = summarise_candidate(candidate.name, frames);
    if (key_frames.back() == tracks.frames - 1 && tracks.frames > 1) {
      const auto poses =
          interpolate_object_trajectory(key_frames, key_poses, object_origin, tracks.frames);
      std::vector<bool> measured(poses.size(), false);
      for (const int t : key_frames) measured[static_cast<size_t>(t)] = true;
      outcome.motion = base_frame_motion(poses, measured, observation.T_base_camera);
    } else {
      outcome.result.reject_reason =
          "the final frame's goal pose cannot be solved: " + frames.back().invalid_reason;
    }
    timings.pnp_s += seconds_since(t_pose);
    return outcome;
  };
  select_first_processable(batch, process, run);
  run.timings.total_s = seconds_since(start);
  write_baseline_diagnostics(options, run, config);
  return run;
}

std::unique_ptr<core::MotionEstimator> make_rekep_style_estimator() {
  return std::make_unique<RekepStyleEstimator>();
}

}  // namespace gv2r::exp
