#pragma once
// RIGVid-style motion estimation (Patel et al. 2025), Phases 1-3 of
// the `rigvid_style` method. No rigid-geometric filter: semantic screening happens before,
// in the run. Per candidate:
//  1. the estimated depth video (CandidateVideo::mono_depth) is aligned to the real first
//     depth frame by ONE affine map alpha d + beta, least squares on a window at the mask
//     median (baselines.rigvid.align_window_px), applied to every frame;
//  2. the semantic anchors (the same sampler and tracker as GenVid2Robot) are tracked and
//     lifted to 3D with the aligned depth of each frame;
//  3. the per-frame 6D object pose is the least-squares rigid fit of the lifted points onto
//     their frame-0 positions -- the stand-in for FoundationPose (model-based, needs a mesh);
//  4. the object trajectory is smoothed (Savitzky-Golay) and retargeted through a fixed
//     object-to-gripper transform, T_eef(t) = T_obj_smooth(t) T_obj_eef, which is the
//     smoothed relative motion applied to the grasp-time TCP: motion = smoothed dT.
// Selection: the first candidate (in batch order, i.e. the first screened one) whose alignment
// succeeds and at least baselines.rigvid.min_valid_fraction of whose frames got a pose. There
// is no reprojection gate: a non-rigid candidate still yields a motion.

#include <memory>

#include "experiments/baselines/baseline_estimator.hpp"

namespace gv2r::exp {

/// Throws InputError on bad files (a candidate without mono_depth, unreadable video or depth
/// frames, a depth video with fewer frames than its video) or config values.
class RigvidStyleEstimator final : public BaselineEstimator {
 public:
  std::string method() const override { return "rigvid_style"; }

 protected:
  std::unique_ptr<BaselineSteps> begin(const core::SceneBundle& observation,
                                       const std::vector<core::CandidateVideo>& batch,
                                       const core::Config& config,
                                       const core::VerifyRunOptions& options) const override;
};

std::unique_ptr<core::MotionEstimator> make_rigvid_style_estimator();

}  // namespace gv2r::exp
