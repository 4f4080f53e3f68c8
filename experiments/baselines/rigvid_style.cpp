#include "experiments/baselines/rigvid_style.hpp"

#include "core/anchors/anchor_sampler.hpp"
#include "core/common/error.hpp"
#include "core/tracking/track_candidate.hpp"
#include "experiments/baselines/baseline_params.hpp"
#include "experiments/baselines/depth_alignment.hpp"
#include "experiments/baselines/depth_video.hpp"
#include "experiments/baselines/frame_to_first_motion.hpp"

namespace gv2r::exp {
namespace {

// RIGVid's steps of one call (rigvid_style.hpp): the semantic anchors; per candidate the affine
// depth alignment, tracking and the frame-to-first fit.
class RigvidSteps final : public BaselineSteps {
 public:
  RigvidSteps(const core::SceneBundle& observation, const std::vector<core::CandidateVideo>& batch,
              const core::Config& config, const core::VerifyRunOptions& options)
      : observation_(observation),
        config_(config),
        params_(RigvidParams::from_config(config)),
        tracking_(baseline_tracking_params(config, options)) {
    require_mono_depth(batch, "rigvid_style");
  }

  core::AnchorSet sample_points() override {
    return core::sample_anchors(observation_, core::AnchorParams::from_config(config_));
  }

  void prepare(const core::AnchorSet& anchors) override {
    mask_ = observation_.object_mask();
    align_centre_ = mask_median_pixel(mask_);
    object_origin_ = mean_p_camera(anchors);
  }

  CandidateOutcome process(const core::CandidateVideo& candidate, const core::AnchorSet& anchors,
                           core::VerifyTimings& timings) override;

 private:
  const core::SceneBundle& observation_;
  const core::Config& config_;
  const RigvidParams params_;
  const core::TrackingParams tracking_;
  cv::Mat mask_;
  Eigen::Vector2i align_centre_ = Eigen::Vector2i::Zero();
  Eigen::Vector3d object_origin_ = Eigen::Vector3d::Zero();
};

CandidateOutcome RigvidSteps::process(const core::CandidateVideo& candidate,
                                      const core::AnchorSet& anchors,
                                      core::VerifyTimings& timings) {
  CandidateOutcome outcome;
  auto t_pose = Clock::now();
  const DepthVideo depth(candidate.mono_depth, camera_size(observation_), params_.png_scale);
  // ONE affine map from frame 0, applied to every frame (RIGVid).
  const auto map = fit_affine_depth(depth.frame(0), observation_.depth_m, mask_, align_centre_,
                                    params_.align_window_px, params_.min_align_pixels);
  timings.pnp_s += seconds_since(t_pose);
  if (!map) {
    outcome.result = rejected_candidate(
        candidate.name, "affine depth alignment failed: fewer than " +
                            std::to_string(params_.min_align_pixels) +
                            " valid depth pairs, constant or inverted depth at the mask median");
    return outcome;
  }
  return track_and_fit_frame_to_first(
      candidate, observation_, tracking_,
      [&](core::VideoSource& video) {
        return core::track_candidate(observation_.rgb, anchors, video, tracking_, {}, mask_);
      },
      depth, [&](const cv::Mat& estimated) { return map->apply(estimated); }, object_origin_,
      {params_.min_points, tracking_.min_confidence, params_.min_valid_fraction,
       params_.smooth_window, params_.smooth_order, "baselines.rigvid.min_valid_fraction",
       "anchors"},
      timings);
}

}  // namespace

std::unique_ptr<BaselineSteps> RigvidStyleEstimator::begin(
    const core::SceneBundle& observation, const std::vector<core::CandidateVideo>& batch,
    const core::Config& config, const core::VerifyRunOptions& options) const {
  return std::make_unique<RigvidSteps>(observation, batch, config, options);
}

std::unique_ptr<core::MotionEstimator> make_rigvid_style_estimator() {
  return std::make_unique<RigvidStyleEstimator>();
}

}  // namespace gv2r::exp
