#include "experiments/baselines/novaflow_style.hpp"

#include <cmath>

#include <opencv2/imgproc.hpp>

#include "core/common/error.hpp"
#include "core/tracking/dis_tracker.hpp"
#include "experiments/baselines/baseline_params.hpp"
#include "experiments/baselines/baseline_run.hpp"
#include "experiments/baselines/depth_alignment.hpp"
#include "experiments/baselines/depth_video.hpp"
#include "experiments/baselines/frame_to_first_motion.hpp"

namespace gv2r::exp {
core::AnchorSet dense_mask_points(const core::SceneBundle& observation, int stride_px,
                                  double boundary_margin_px) {
  const cv::Mat mask = observation.object_mask();
  // Distance to the nearest pixel outside the mask; the image border counts as outside.
  cv::Mat padded, distance;
  cv::copyMakeBorder(mask, padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, 0);
  cv::distanceTransform(padded, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  core::AnchorSet points;
  for (int v = 0; v < mask.rows; v += stride_px)
    for (int u = 0; u < mask.cols; u += stride_px) {
      if (!mask.at<uchar>(v, u) || distance.at<float>(v + 1, u + 1) <= boundary_margin_px) continue;
      core::Anchor point;
      point.id = static_cast<int>(points.size());
      for (const auto& part : observation.parts)
        if (part.mask.at<uchar>(v, u)) {
          point.part = part.name;
          break;
        }
      point.uv = {static_cast<double>(u), static_cast<double>(v)};
      const float z = observation.depth_m.at<float>(v, u);
      point.p_camera =
          z > 0.0f ? observation.intrinsics.back_project(u, v, z) : Eigen::Vector3d::Zero().eval();
      points.push_back(point);
    }
  return points;
}

core::VerifyRun NovaflowStyleEstimator::estimate(const core::SceneBundle& observation,
                                                 const std::vector<core::CandidateVideo>& batch,
                                                 const core::Config& config,
                                                 const core::VerifyRunOptions& options) {
  const auto start = Clock::now();
  const NovaflowParams params = NovaflowParams::from_config(config);
  // Dense flow always comes from DIS here (NovaFlow tracks the whole mask densely) with the
  // baseline's own preset; the tracking section supplies the confidence rule and fit mode.
  core::TrackingParams tracking = core::tracking_params_from_config(config);
  tracking.dis_preset = params.dis_preset;
  require_mono_depth(batch, "novaflow_style");
  core::VerifyRun run;
  auto t0 = Clock::now();
  run.result.anchors =
      dense_mask_points(observation, params.grid_stride_px, params.boundary_margin_px);
  run.timings.anchors_s = seconds_since(t0);
  core::require_input(static_cast<int>(run.result.anchors.size()) >= params.min_points,
                      "novaflow_style: the object mask yields " +
                          std::to_string(run.result.anchors.size()) +
                          " flow points, fewer than baselines.novaflow.min_points = " +
                          std::to_string(params.min_points));
  const cv::Mat mask = observation.object_mask();
  Eigen::Vector3d object_origin = Eigen::Vector3d::Zero();
  int with_depth = 0;
  for (const auto& point : run.result.anchors)
    if (point.p_camera.z() > 0.0) {
      object_origin += point.p_camera;
      ++with_depth;
    }
  if (with_depth > 0) object_origin /= with_depth;
  const core::Intrinsics& K = observation.intrinsics;
  const cv::Size camera_size(observation.rgb.cols, observation.rgb.rows);

  auto process = [&](const core::CandidateVideo& candidate,
                     core::VerifyTimings& timings) -> CandidateOutcome {
    CandidateOutcome outcome;
    auto t_pose = Clock::now();
    const DepthVideo depth(candidate.mono_depth, camera_size, params.png_scale);
    const auto scale = fit_median_scale(depth.frame(0), observation.depth_m, mask);
    timings.pnp_s += seconds_since(t_pose);
    if (!scale) {
      outcome.result = rejected_candidate(
          candidate.name, "median depth scale failed: no mask pixel valid in both depths");
      return outcome;
    }
    const auto t_track = Clock::now();
    core::VideoSource video = open_candidate_video(candidate, observation, tracking);
    const core::Tracks flow = core::track_dis(observation.rgb, run.result.anchors, video, tracking);
    timings.tracking_s += seconds_since(t_track);
    t_pose = Clock::now();
    outcome =
        frame_to_first_motion(candidate.name, flow, depth,
                              [&](const cv::Mat& estimated) { return scale->apply(estimated); }, K,
                              object_origin, observation.T_base_camera,
                              {params.min_points, tracking.min_confidence,
                               params.min_valid_fraction, params.smooth_window, params.smooth_order,
                               "baselines.novaflow.min_valid_fraction", "flow points"});
    timings.pnp_s += seconds_since(t_pose);
    return outcome;
  };
  select_first_processable(batch, process, run);
  run.timings.total_s = seconds_since(start);
  write_baseline_diagnostics(options, run, config);
  return run;
}

std::unique_ptr<core::MotionEstimator> make_novaflow_style_estimator() {
  return std::make_unique<NovaflowStyleEstimator>();
}

}  // namespace gv2r::exp
