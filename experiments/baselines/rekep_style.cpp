#include "experiments/baselines/rekep_style.hpp"

#include <cmath>

#include "core/anchors/anchor_sampler.hpp"
#include "core/tracking/track_candidate.hpp"
#include "core/verify/pnp_solver.hpp"
#include "experiments/baselines/baseline_params.hpp"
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

namespace {

// ReKep's steps of one call (rekep_style.hpp): the semantic keypoints; per candidate tracking,
// the subgoal poses and the interpolated motion between them.
class RekepSteps final : public BaselineSteps {
 public:
  RekepSteps(const core::SceneBundle& observation, const core::Config& config,
             const core::VerifyRunOptions& options)
      : observation_(observation),
        config_(config),
        params_(RekepParams::from_config(config)),
        tracking_(baseline_tracking_params(config, options)) {
    // ReKep's subgoal solver minimises the constraint costs of ALL keypoints: a least-squares
    // pose with every visible keypoint an inlier (no RANSAC consensus, which would act as a
    // rigidity gate), warm-started from the previous subgoal's pose.
    pnp_.inlier_threshold_px = 1e6;
    pnp_.warm_start_min_inlier_ratio = 0.0;
  }

  // ReKep's keypoints are KMeans centres per mask: the semantic strategy, always.
  core::AnchorSet sample_points() override {
    return core::sample_semantic_anchors(observation_, core::AnchorParams::from_config(config_));
  }

  void prepare(const core::AnchorSet& keypoints) override {
    object_origin_ = mean_p_camera(keypoints);
    object_mask_ = observation_.object_mask();
  }

  CandidateOutcome process(const core::CandidateVideo& candidate, const core::AnchorSet& keypoints,
                           core::VerifyTimings& timings) override;

 private:
  void solve_subgoals(const core::Tracks& tracks, const core::AnchorSet& keypoints,
                      std::vector<core::FrameEstimate>& frames, std::vector<int>& key_frames,
                      std::vector<core::Pose>& key_poses) const;

  const core::SceneBundle& observation_;
  const core::Config& config_;
  const RekepParams params_;
  const core::TrackingParams tracking_;
  core::PnpOptions pnp_;
  Eigen::Vector3d object_origin_ = Eigen::Vector3d::Zero();
  cv::Mat object_mask_;
};

CandidateOutcome RekepSteps::process(const core::CandidateVideo& candidate,
                                     const core::AnchorSet& keypoints,
                                     core::VerifyTimings& timings) {
  CandidateOutcome outcome;
  const auto t_track = Clock::now();
  core::VideoSource video = open_candidate_video(candidate, observation_, tracking_);
  const core::Tracks tracks =
      core::track_candidate(observation_.rgb, keypoints, video, tracking_, {}, object_mask_);
  timings.tracking_s += seconds_since(t_track);
  const auto t_pose = Clock::now();
  std::vector<core::FrameEstimate> frames(static_cast<size_t>(tracks.frames));
  for (int t = 0; t < tracks.frames; ++t) {
    frames[static_cast<size_t>(t)].t = t;
    frames[static_cast<size_t>(t)].invalid_reason = "not a subgoal frame (interpolated)";
  }
  // Frame 0 is the observation itself: the start of the motion.
  frames[0].valid = true;
  frames[0].inliers = static_cast<int>(keypoints.size());
  frames[0].invalid_reason.clear();
  std::vector<int> key_frames{0};
  std::vector<core::Pose> key_poses{core::Pose::Identity()};
  solve_subgoals(tracks, keypoints, frames, key_frames, key_poses);
  outcome.result = summarise_candidate(candidate.name, frames);
  if (key_frames.back() == tracks.frames - 1 && tracks.frames > 1) {
    const auto poses =
        interpolate_object_trajectory(key_frames, key_poses, object_origin_, tracks.frames);
    std::vector<bool> measured(poses.size(), false);
    for (const int t : key_frames) measured[static_cast<size_t>(t)] = true;
    outcome.motion = base_frame_motion(poses, measured, observation_.T_base_camera);
  } else {
    outcome.result.reject_reason =
        "the final frame's goal pose cannot be solved: " + frames.back().invalid_reason;
  }
  timings.pnp_s += seconds_since(t_pose);
  return outcome;
}

// The object's pose at each subgoal frame from its visible keypoints, warm-started from the
// previous subgoal's; solved subgoals are appended to key_frames and key_poses.
void RekepSteps::solve_subgoals(const core::Tracks& tracks, const core::AnchorSet& keypoints,
                                std::vector<core::FrameEstimate>& frames,
                                std::vector<int>& key_frames,
                                std::vector<core::Pose>& key_poses) const {
  for (const int t : subgoal_frames(tracks.frames, params_.intermediate_subgoals)) {
    core::FrameEstimate& estimate = frames[static_cast<size_t>(t)];
    std::vector<Eigen::Vector3d> points;
    std::vector<Eigen::Vector2d> pixels;
    for (int k = 0; k < tracks.anchors; ++k)
      if (tracks.alpha(t, k) >= tracking_.min_confidence && tracks.alpha(t, k) > 0.0) {
        points.push_back(keypoints[static_cast<size_t>(k)].p_camera);
        pixels.push_back(tracks.at(t, k));
      }
    if (static_cast<int>(points.size()) < params_.min_keypoints) {
      estimate.invalid_reason = "subgoal frame: only " + std::to_string(points.size()) +
                                " keypoints visible (need " +
                                std::to_string(params_.min_keypoints) + ")";
      continue;
    }
    const core::PnpSolution solution =
        core::solve_pnp(observation_.intrinsics, points, pixels, &key_poses.back(), pnp_);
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
}

}  // namespace

std::unique_ptr<BaselineSteps> RekepStyleEstimator::begin(
    const core::SceneBundle& observation, const std::vector<core::CandidateVideo>&,
    const core::Config& config, const core::VerifyRunOptions& options) const {
  return std::make_unique<RekepSteps>(observation, config, options);
}

std::unique_ptr<core::MotionEstimator> make_rekep_style_estimator() {
  return std::make_unique<RekepStyleEstimator>();
}

}  // namespace gv2r::exp
