#include "core/tracking/lk_anchor_usability.hpp"

#include <memory>

namespace gv2r::core {

bool lk_template_usable(const AnchorTemplate& tmpl, cv::Size image_size) {
  const Eigen::Vector2d& uv = tmpl.uv();
  return tmpl.textured() && uv.x() >= 0 && uv.y() >= 0 && uv.x() <= image_size.width - 1.0 &&
         uv.y() <= image_size.height - 1.0;
}

LkAnchorUsability::LkAnchorUsability(const cv::Mat& first_frame_bgr, const TrackingParams& params,
                                     const cv::Mat& object_mask)
    : support_(params.mask_templates ? lk_template_support(object_mask) : cv::Mat()),
      size_(first_frame_bgr.size()),
      window_px_(params.window_px),
      min_texture_(params.min_texture) {
  reference_.build(first_frame_bgr, params.window_px, params.pyramid_levels);
}

bool LkAnchorUsability::usable(const Eigen::Vector2d& uv) const {
  return lk_template_usable(AnchorTemplate(reference_, uv, window_px_, min_texture_, support_),
                            size_);
}

std::function<bool(const Eigen::Vector2d&)> tracker_anchor_usability(const cv::Mat& first_frame_bgr,
                                                                     const TrackingParams& params,
                                                                     const cv::Mat& object_mask) {
  if (params.tracker != TrackerKind::lk) return {};
  auto rule = std::make_shared<const LkAnchorUsability>(first_frame_bgr, params, object_mask);
  return [rule](const Eigen::Vector2d& uv) { return rule->usable(uv); };
}

}  // namespace gv2r::core
