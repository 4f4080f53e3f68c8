#include "experiments/baselines/frame_to_first_motion.hpp"

#include <cmath>

#include "core/common/error.hpp"
#include "experiments/baselines/frame_to_first_fit.hpp"
#include "experiments/baselines/object_trajectory.hpp"

namespace gv2r::exp {

CandidateOutcome frame_to_first_motion(const std::string& name, const core::Tracks& tracks,
                                       const DepthVideo& depth, const DepthCalibration& calibrate,
                                       const core::Intrinsics& K,
                                       const Eigen::Vector3d& object_origin_camera,
                                       const core::Pose& T_base_camera,
                                       const FrameToFirstMotionParams& params) {
  core::require_input(depth.frame_count() >= tracks.frames,
                      depth.folder().string() + ": " + std::to_string(depth.frame_count()) +
                          " depth frames for a video of " + std::to_string(tracks.frames) +
                          " frames");
  FrameToFirstFit fit(K, params.min_points);
  std::vector<core::FrameEstimate> frames;
  int valid_frames = 0;
  for (int t = 0; t < tracks.frames; ++t) {
    const cv::Mat depth_m = calibrate(depth.frame(t));
    frames.push_back(fit.add(t, lift_tracks(tracks, t, depth_m, K, params.min_confidence), tracks));
    valid_frames += frames.back().valid ? 1 : 0;
  }
  CandidateOutcome outcome;
  outcome.result = summarise_candidate(name, frames);
  const int needed = static_cast<int>(std::ceil(params.min_valid_fraction * frames.size()));
  if (valid_frames > 0 && valid_frames >= needed) {
    outcome.motion = smoothed_base_motion(frames, object_origin_camera, params.smooth_window,
                                          params.smooth_order, T_base_camera);
  } else {
    outcome.result.reject_reason = std::to_string(valid_frames) + " of " +
                                   std::to_string(frames.size()) + " frames got a pose (" +
                                   params.valid_fraction_key + " needs " + std::to_string(needed) +
                                   "; a pose needs " + std::to_string(params.min_points) + " " +
                                   params.points_what + " lifted with valid depth)";
  }
  return outcome;
}

CandidateOutcome track_and_fit_frame_to_first(
    const core::CandidateVideo& candidate, const core::SceneBundle& observation,
    const core::TrackingParams& tracking, const TrackPoints& track, const DepthVideo& depth,
    const DepthCalibration& calibrate, const Eigen::Vector3d& object_origin_camera,
    const FrameToFirstMotionParams& params, core::VerifyTimings& timings) {
  const auto t_track = Clock::now();
  core::VideoSource video = open_candidate_video(candidate, observation, tracking);
  const core::Tracks tracks = track(video);
  timings.tracking_s += seconds_since(t_track);
  const auto t_pose = Clock::now();
  CandidateOutcome outcome =
      frame_to_first_motion(candidate.name, tracks, depth, calibrate, observation.intrinsics,
                            object_origin_camera, observation.T_base_camera, params);
  timings.pnp_s += seconds_since(t_pose);
  return outcome;
}

}  // namespace gv2r::exp
