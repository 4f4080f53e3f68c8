#pragma once
// Where the held object's first-frame anchors really are in a live camera image.
//
// Phase 5 reads the held object's depth at its anchors. Projecting the anchors moved by the
// nominal motion is not enough: when the object is displaced sideways (calibration residual,
// grasp slip), the projected window lands on another part of the object whose depth differs
// for reasons unrelated to the depth error, and the correction then chases that bias. So each
// anchor is searched near its projection by its own appearance in O0 (the same affine
// template alignment as the built-in tracker, core/tracking/anchor_template.hpp), and depth
// is read where it is found. An anchor that does not match its template well (hidden by the
// gripper, turned away) is not used in that image.

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "core/anchors/anchor_set.hpp"
#include "core/tracking/anchor_template.hpp"
#include "core/tracking/frame_pyramid.hpp"

namespace gv2r::hw {

struct AnchorRelocalizerOptions {
  int window_px = 21;           ///< template side (odd), as tracking.window_px
  int pyramid_levels = 3;       ///< search from this coarse level down (bridges the offset)
  double min_ncc = 0.8;         ///< least template correlation of a found anchor
  double max_offset_px = 40.0;  ///< a match farther than this from the prediction is rejected
  double min_texture = 0.1;     ///< as tracking.min_texture
  bool operator==(const AnchorRelocalizerOptions&) const = default;
};

class AnchorRelocalizer {
 public:
  /// `first_rgb`: O0 (CV_8UC3), the image the anchors were sampled in.
  AnchorRelocalizer(const cv::Mat& first_rgb, const core::AnchorSet& anchors,
                    const AnchorRelocalizerOptions& options);

  /// Per anchor, its position in `rgb` (same size as O0) searched near `predicted_uv` (its
  /// projection), or nothing when it is not found there. Call once per image, in time order:
  /// a search starts at the projection plus the held object's offset from it in the previous
  /// image (the median over the anchors found there, per axis, the upper middle value for an
  /// even count; zero at first, when the object still rests where O0 saw it), with each
  /// anchor's last local deformation.
  std::vector<std::optional<Eigen::Vector2d>> locate(
      const cv::Mat& rgb, const std::vector<Eigen::Vector2d>& predicted_uv);

 private:
  AnchorRelocalizerOptions options_;
  cv::Size size_;
  std::vector<core::AnchorTemplate> templates_;
  std::vector<Eigen::Matrix2d> deformation_;  // last found linear part of each anchor's warp
  Eigen::Vector2d offset_ = Eigen::Vector2d::Zero();  // found - predicted, last image
  core::FramePyramid frame_;
  core::AnchorTemplate::Workspace workspace_;
};

}  // namespace gv2r::hw
