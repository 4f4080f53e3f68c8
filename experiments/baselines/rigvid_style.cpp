#include "experiments/baselines/rigvid_style.hpp"

#include "core/anchors/anchor_sampler.hpp"
#include "core/common/error.hpp"
#include "core/tracking/track_candidate.hpp"
#include "experiments/baselines/baseline_params.hpp"
#include "experiments/baselines/baseline_run.hpp"
#include "experiments/baselines/depth_alignment.hpp"
#include "experiments/baselines/depth_video.hpp"
#include "experiments/baselines/frame_to_first_motion.hpp"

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
        core::track_candidate(observation.rgb, run.result.anchors, video, tracking, {}, mask);
    timings.tracking_s += seconds_since(t_track);
    t_pose = Clock::now();
    outcome =
        frame_to_first_motion(candidate.name, tracks, depth,
                              [&](const cv::Mat& estimated) { return map->apply(estimated); }, K,
                              object_origin, observation.T_base_camera,
                              {params.min_points, tracking.min_confidence,
                               params.min_valid_fraction, params.smooth_window, params.smooth_order,
                               "baselines.rigvid.min_valid_fraction", "anchors"});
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
