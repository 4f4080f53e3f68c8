#pragma once
// NovaFlow-style motion estimation (Li et al. 2025), Phases 1-3 of
// the `novaflow_style` method. Per candidate:
//  1. dense object flow: the object-mask pixels of the real first frame on a grid
//     (baselines.novaflow.grid_stride_px, away from the mask edge) followed through the video
//     by core's DIS dense-flow tracker (tracking/dis_tracker.hpp, forward-backward confidence);
//  2. the estimated depth video calibrated by ONE median scale on frame 0,
//     s = median(real depth in mask) / median(estimated depth in mask), applied to every frame;
//  3. the flow points lifted to 3D per frame, frame-to-first relative poses by Kabsch/SVD;
//  4. no reprojection-consistency gate; optional Savitzky-Golay smoothing (default none).
// Selection: the first candidate whose calibration succeeds and at least
// baselines.novaflow.min_valid_fraction of whose frames got a pose. The result's anchors are the
// dense flow points (part = the part mask they lie in).

#include <memory>

#include "core/anchors/anchor_set.hpp"
#include "core/io/scene_bundle.hpp"
#include "experiments/baselines/baseline_estimator.hpp"

namespace gv2r::exp {

/// The dense flow points: every `stride_px`-th pixel (u and v multiples of the stride) of the
/// object mask whose distance to the mask edge exceeds `boundary_margin_px`; p_camera from the
/// real depth (zero where it is invalid). Ids 0..N-1 in row-major order.
core::AnchorSet dense_mask_points(const core::SceneBundle& observation, int stride_px,
                                  double boundary_margin_px);

/// Throws InputError on bad files (a candidate without mono_depth, unreadable frames) or config
/// values, or when the mask yields too few points.
class NovaflowStyleEstimator final : public BaselineEstimator {
 public:
  std::string method() const override { return "novaflow_style"; }

 protected:
  std::unique_ptr<BaselineSteps> begin(const core::SceneBundle& observation,
                                       const std::vector<core::CandidateVideo>& batch,
                                       const core::Config& config,
                                       const core::VerifyRunOptions& options) const override;
};

std::unique_ptr<core::MotionEstimator> make_novaflow_style_estimator();

}  // namespace gv2r::exp
