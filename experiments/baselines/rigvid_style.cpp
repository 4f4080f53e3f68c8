#include "experiments/baselines/rigvid_style.hpp"

#include <cmath>

#include "core/anchors/anchor_sampler.hpp"
#include "core/common/error.hpp"
#include "core/tracking/track_candidate.hpp"
#include "experiments/baselines/baseline_params.hpp"
#include "experiments/baselines/baseline_run.hpp"
#include "experiments/baselines/depth_alignment.hpp"
#include "experiments/baselines/depth_video.hpp"
#include "experiments/baselines/frame_to_first_fit.hpp"
#include "experiments/baselines/object_trajectory.hpp"

namespace gv2r::exp {
core::VerifyRun RigvidStyleEstimator::estimate(const core::SceneBundle& observation,
                                               const std::vector<core::CandidateVideo>& batch,
                                               const core::Config& config,
                                               const core::VerifyRunOptions& options) {
  const auto start = Clock::now();
  const RigvidParams params = RigvidParams::from_config(config);
  const core::TrackingParams tracking = baseline_tracking_params(config, options);
  require_mono_depth(batch, "rigvid_style");
  core::VerifyRun run;
  auto t0 = Clock::now();
  run.result.anchors = core::sample_anchors(observation, core::AnchorParams::from_config(config));
  run.timings.anchors_s = seconds_since(t0);
  const cv::Mat mask = observation.object_mask();
  const Eigen::Vector2i align_centre = mask_median_pixel(mask);
  Eigen::Vector3d object_origin = Eigen::Vector3d::Zero();
  for (const auto& anchor : run.result.anchors) object_origin += anchor.p_camera;
  object_origin /= static_cast<double>(run.result.anchors.size());
  const core::Intrinsics& K = observation.intrinsics;
  const cv::Size camera_size(observation.rgb.cols, observation.rgb.rows);

  auto process = [&](const core::CandidateVideo& candidate,
                     core::VerifyTimings& timings) -> CandidateOutcome {
    CandidateOutcome outcome;
    auto t_pose = Clock::now();
    const DepthVideo depth(candidate.mono_depth, camera_size, params.png_scale);
    // ONE affine map from frame 0, applied to every frame (RIGVid).
    const auto map = fit_affine_depth(depth.frame(0), observation.depth_m, mask, align_centre,
                                      params.align_window_px, params.min_align_pixels);
    timings.pnp_s += seconds_since(t_pose);
    if (!map) {
      outcome.result = rejected_candidate(
          candidate.name, "affine depth alignment failed: fewer than " +
                              std::to_string(params.min_align_pixels) +
                              " valid depth pairs, constant or inverted depth at the mask median");
      return outcome;
    }
    const auto t_track = Clock::now();
    core::VideoSource video = open_candidate_video(candidate, observation, tracking);
    const core::Tracks tracks =
        core::track_candidate(observation.rgb, run.result.anchors, video, tracking);
    timings.tracking_s += seconds_since(t_track);
    core::require_input(depth.frame_count() >= tracks.frames,
                        depth.folder().string() + ": " + std::to_string(depth.frame_count()) +
                            " depth frames for a video of " + std::to_string(tracks.frames) +
                            " frames");
    t_pose = Clock::now();
    FrameToFirstFit fit(K, params.min_points);
    std::vector<core::FrameEstimate> frames;
    int valid_frames = 0;
    for (int t = 0; t < tracks.frames; ++t) {
      const cv::Mat depth_m = map->apply(depth.frame(t));
      frames.push_back(
          fit.add(t, lift_tracks(tracks, t, depth_m, K, tracking.min_confidence), tracks));
      valid_frames += frames.back().valid ? 1 : 0;
    }
    outcome.result = summarise_candidate(candidate.name, frames);
    const int needed = static_cast<int>(std::ceil(params.min_valid_fraction * frames.size()));
    if (valid_frames > 0 && valid_frames >= needed) {
      outcome.motion = smoothed_base_motion(frames, object_origin, params.smooth_window,
                                            params.smooth_order, observation.T_base_camera);
    } else {
      outcome.result.reject_reason =
          std::to_string(valid_frames) + " of " + std::to_string(frames.size()) +
          " frames got a pose (baselines.rigvid.min_valid_fraction needs " +
          std::to_string(needed) + "; a pose needs " + std::to_string(params.min_points) +
          " anchors lifted with valid depth)";
    }
    timings.pnp_s += seconds_since(t_pose);
    return outcome;
  };
  select_first_processable(batch, process, run);
  run.timings.total_s = seconds_since(start);
  write_baseline_diagnostics(options, run, config);
  return run;
}

std::unique_ptr<core::MotionEstimator> make_rigvid_style_estimator() {
  return std::make_unique<RigvidStyleEstimator>();
}

}  // namespace gv2r::exp
