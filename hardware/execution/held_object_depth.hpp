#pragma once
// The depth measurement of Phase 5 on the held object: the first-frame anchors (on the
// object's visible surface in O0), moved by the nominal motion, give each anchor's expected
// depth; its measured depth is read in the live depth image where the anchor is found by its
// O0 appearance (anchor_relocalizer.hpp; or, without that, at its projection); per anchor the
// median valid depth of a small window is compared with the anchor's expected depth. Anchors whose
// difference exceeds a gate look at another surface (the gripper, a self-occluding face, the
// background) and are skipped; e_d is the median of the remaining differences (d_rs - d_exp of the
// paper, read on the grasp neighbourhood). Both medians take the mean of the two middle values
// for an even count.

#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "core/geometry/camera.hpp"

namespace gv2r::hw {

struct HeldObjectDepthOptions {
  int window_radius_px = 2;  ///< (2r+1)^2 pixels around each projected anchor
  double gate_m = 0.02;      ///< |measured - expected| beyond this: another surface
  int min_anchors = 3;       ///< fewer usable anchors: no measurement (correction zero)
  bool relocalize = true;    ///< read depth where each anchor is found, not where projected
  bool operator==(const HeldObjectDepthOptions&) const = default;
};

struct HeldObjectDepth {
  double depth_error_m = 0.0;  ///< median(measured - expected) over the used anchors
  int anchors_used = 0;
};

/// `expected_p_camera`: where the anchors should be now (camera frame, metres); `depth_m`
/// CV_32F metres, 0 = invalid. Depth is read at `observed_uv[k]` when given (where anchor k
/// was found in the image, anchor_relocalizer.hpp; an anchor without a position is skipped),
/// otherwise at the projection of its expected position. nullopt when fewer than min_anchors
/// are usable.
std::optional<HeldObjectDepth> measure_held_object_depth(
    const cv::Mat& depth_m, const core::Intrinsics& K,
    const std::vector<Eigen::Vector3d>& expected_p_camera, const HeldObjectDepthOptions& options,
    const std::vector<std::optional<Eigen::Vector2d>>* observed_uv = nullptr);

}  // namespace gv2r::hw
