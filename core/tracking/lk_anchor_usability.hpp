#pragma once
// Which anchors the built-in tracker (`tracking.tracker: lk`) can follow at all. The tracker
// applies this rule to every anchor in I0 (an anchor that fails it is invisible in every
// frame); the anchor sampler applies the same rule, so that it places no anchor the tracker
// cannot use.

#include <Eigen/Core>
#include <functional>
#include <opencv2/core.hpp>

#include "core/tracking/anchor_template.hpp"
#include "core/tracking/frame_pyramid.hpp"
#include "core/tracking/template_support.hpp"
#include "core/tracking/tracking_params.hpp"

namespace gv2r::core {

/// True when the tracker can localise `tmpl`, an I0 template for an image of `image_size`:
/// textured at full resolution (AnchorTemplate::textured, which includes the support rule
/// AnchorTemplate::kMinSupportFraction) and centred inside the image.
bool lk_template_usable(const AnchorTemplate& tmpl, cv::Size image_size);

/// The rule above for arbitrary positions in I0, with the tracker's window, texture threshold
/// and (with tracking.mask_templates) lk_template_support(`object_mask`). Builds I0's pyramid once.
class LkAnchorUsability {
 public:
  LkAnchorUsability(const cv::Mat& first_frame_bgr, const TrackingParams& params,
                    const cv::Mat& object_mask);
  bool usable(const Eigen::Vector2d& uv) const;

 private:
  FramePyramid reference_;
  cv::Mat support_;
  cv::Size size_;
  int window_px_;
  double min_texture_;
};

/// The usability test the anchor sampler takes: `usable(uv)` of an LkAnchorUsability when
/// `params.tracker` is lk; empty (every position usable) for the other trackers, whose rules
/// differ.
std::function<bool(const Eigen::Vector2d&)> tracker_anchor_usability(const cv::Mat& first_frame_bgr,
                                                                     const TrackingParams& params,
                                                                     const cv::Mat& object_mask);

}  // namespace gv2r::core
