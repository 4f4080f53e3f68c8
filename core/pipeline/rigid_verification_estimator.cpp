// GenVid2Robot's own Phases 1-3 behind the MotionEstimator interface (motion_estimator.hpp).

#include "core/pipeline/motion_estimator.hpp"
#include "core/tracking/tracking_params.hpp"

namespace gv2r::core {
namespace {

class RigidVerificationEstimator final : public MotionEstimator {
 public:
  std::string method() const override { return "genvid2robot"; }

  VerifyRun estimate(const SceneBundle& observation, const std::vector<CandidateVideo>& batch,
                     const Config& config, const VerifyRunOptions& options) override {
    const TrackingParams tracking = TrackingParams::from_config(config);
    const cv::Size camera_size(observation.rgb.cols, observation.rgb.rows);
    return run_verify(
        observation, batch.size(),
        [&](size_t i) {
          return VideoSource(batch[i].video, camera_size, tracking.fit_mode,
                             tracking.aspect_tolerance);
        },
        config, options);
  }
};

}  // namespace

std::unique_ptr<MotionEstimator> make_rigid_verification_estimator() {
  return std::make_unique<RigidVerificationEstimator>();
}

}  // namespace gv2r::core
