#pragma once
// ReKep-style motion estimation (Huang et al. 2024), Phases 1-3 of
// the `rekep_style` method. Per candidate:
//  1. keypoints: KMeans with 5 centres per part mask (our anchor sampler's semantic strategy,
//     whatever anchors.strategy says), tracked with the configured tracker;
//  2. goal relations taken from the candidate's FINAL frame, plus at most two intermediate
//     subgoal frames evenly spaced in time (baselines.rekep.intermediate_subgoals): at each
//     subgoal frame the object's pose is solved from its keypoint constraints: the first-frame
//     3D keypoints must project onto their tracked pixels, a least-squares pose over ALL
//     visible keypoints (no RANSAC consensus and no acceptance gate);
//  3. the motion between subgoals is the geodesic interpolation of the object poses
//     (core::interpolate): a continuous rotation (pouring) is under-specified between them.
// Only subgoal frames are measured (FrameEstimate valid, MotionSample verified); the
// interpolated frames are marked not verified. The first candidate whose final frame can be
// solved is selected.

#include <memory>
#include <vector>

#include "experiments/baselines/baseline_estimator.hpp"

namespace gv2r::exp {

/// Subgoal frames of a video of `frame_count` frames: round(i (T-1) / (n+1)) for
/// i = 1..n+1 (the last one is the final frame T-1), duplicates and frame 0 removed.
std::vector<int> subgoal_frames(int frame_count, int intermediate_subgoals);

/// Throws InputError on bad files or config values.
class RekepStyleEstimator final : public BaselineEstimator {
 public:
  std::string method() const override { return "rekep_style"; }

 protected:
  std::unique_ptr<BaselineSteps> begin(const core::SceneBundle& observation,
                                       const std::vector<core::CandidateVideo>& batch,
                                       const core::Config& config,
                                       const core::VerifyRunOptions& options) const override;
};

std::unique_ptr<core::MotionEstimator> make_rekep_style_estimator();

}  // namespace gv2r::exp
