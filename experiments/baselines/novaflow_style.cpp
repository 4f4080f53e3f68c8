#include "experiments/baselines/novaflow_style.hpp"

#include <cmath>

#include <opencv2/imgproc.hpp>

#include "core/common/error.hpp"
#include "core/tracking/dis_tracker.hpp"
#include "experiments/baselines/baseline_params.hpp"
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

namespace {

// NovaFlow's steps of one call (novaflow_style.hpp): the dense mask points; per candidate the
// median depth scale, DIS flow and the frame-to-first fit.
class NovaflowSteps final : public BaselineSteps {
 public:
  NovaflowSteps(const core::SceneBundle& observation,
                const std::vector<core::CandidateVideo>& batch, const core::Config& config)
      : observation_(observation),
        params_(NovaflowParams::from_config(config)),
        tracking_(core::TrackingParams::from_config(config)) {
    // Dense flow always comes from DIS here (NovaFlow tracks the whole mask densely) with the
    // baseline's own preset; the tracking section supplies the confidence rule and fit mode.
    tracking_.dis_preset = params_.dis_preset;
    require_mono_depth(batch, "novaflow_style");
  }

  core::AnchorSet sample_points() override {
    return dense_mask_points(observation_, params_.grid_stride_px, params_.boundary_margin_px);
  }

  void prepare(const core::AnchorSet& points) override;
  CandidateOutcome process(const core::CandidateVideo& candidate, const core::AnchorSet& points,
                           core::VerifyTimings& timings) override;

 private:
  const core::SceneBundle& observation_;
  const NovaflowParams params_;
  core::TrackingParams tracking_;
  cv::Mat mask_;
  Eigen::Vector3d object_origin_ = Eigen::Vector3d::Zero();
};

// Enough flow points; the object origin is the mean of those with depth.
void NovaflowSteps::prepare(const core::AnchorSet& points) {
  core::require_input(static_cast<int>(points.size()) >= params_.min_points,
                      "novaflow_style: the object mask yields " + std::to_string(points.size()) +
                          " flow points, fewer than baselines.novaflow.min_points = " +
                          std::to_string(params_.min_points));
  mask_ = observation_.object_mask();
  int with_depth = 0;
  for (const auto& point : points)
    if (point.p_camera.z() > 0.0) {
      object_origin_ += point.p_camera;
      ++with_depth;
    }
  if (with_depth > 0) object_origin_ /= with_depth;
}

CandidateOutcome NovaflowSteps::process(const core::CandidateVideo& candidate,
                                        const core::AnchorSet& points,
                                        core::VerifyTimings& timings) {
  CandidateOutcome outcome;
  auto t_pose = Clock::now();
  const DepthVideo depth(candidate.mono_depth, camera_size(observation_), params_.png_scale);
  const auto scale = fit_median_scale(depth.frame(0), observation_.depth_m, mask_);
  timings.pnp_s += seconds_since(t_pose);
  if (!scale) {
    outcome.result = rejected_candidate(
        candidate.name, "median depth scale failed: no mask pixel valid in both depths");
    return outcome;
  }
  return track_and_fit_frame_to_first(
      candidate, observation_, tracking_,
      [&](core::VideoSource& video) {
        return core::track_dis(observation_.rgb, points, video, tracking_);
      },
      depth, [&](const cv::Mat& estimated) { return scale->apply(estimated); }, object_origin_,
      {params_.min_points, tracking_.min_confidence, params_.min_valid_fraction,
       params_.smooth_window, params_.smooth_order, "baselines.novaflow.min_valid_fraction",
       "flow points"},
      timings);
}

}  // namespace

std::unique_ptr<BaselineSteps> NovaflowStyleEstimator::begin(
    const core::SceneBundle& observation, const std::vector<core::CandidateVideo>& batch,
    const core::Config& config, const core::VerifyRunOptions&) const {
  return std::make_unique<NovaflowSteps>(observation, batch, config);
}

std::unique_ptr<core::MotionEstimator> make_novaflow_style_estimator() {
  return std::make_unique<NovaflowStyleEstimator>();
}

}  // namespace gv2r::exp
