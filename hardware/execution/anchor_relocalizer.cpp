#include "hardware/execution/anchor_relocalizer.hpp"

#include <stdexcept>

#include "core/common/statistics.hpp"

namespace gv2r::hw {

AnchorRelocalizer::AnchorRelocalizer(const cv::Mat& first_rgb, const core::AnchorSet& anchors,
                                     const AnchorRelocalizerOptions& options)
    : options_(options), size_(first_rgb.size()) {
  if (first_rgb.empty()) throw std::invalid_argument("AnchorRelocalizer: empty first frame");
  core::FramePyramid reference;
  reference.build(first_rgb, options.window_px, options.pyramid_levels);
  templates_.reserve(anchors.size());
  for (const core::Anchor& a : anchors)
    templates_.emplace_back(reference, a.uv, options.window_px, options.min_texture);
  deformation_.assign(anchors.size(), Eigen::Matrix2d::Identity());
}

std::vector<std::optional<Eigen::Vector2d>> AnchorRelocalizer::locate(
    const cv::Mat& rgb, const std::vector<Eigen::Vector2d>& predicted_uv) {
  if (rgb.size() != size_ || predicted_uv.size() != templates_.size())
    throw std::invalid_argument("AnchorRelocalizer::locate: image size or anchor count differs");
  frame_.build(rgb, options_.window_px, options_.pyramid_levels);
  const core::TemplateAlignOptions align;
  std::vector<std::optional<Eigen::Vector2d>> found(templates_.size());
  std::vector<double> du, dv;  // offsets found - predicted
  for (size_t k = 0; k < templates_.size(); ++k) {
    const Eigen::Vector2d start = predicted_uv[k] + offset_;
    if (!templates_[k].textured() || start.x() < 0 || start.y() < 0 ||
        start.x() > size_.width - 1.0 || start.y() > size_.height - 1.0)
      continue;
    // Coarse to fine from the coarsest level; a search that does not settle there (the
    // coarse window spans the object's outline) starts again one level finer.
    core::AffineWarp warp;
    bool ok = false;
    for (int level = frame_.max_level(); level >= 0 && !ok; --level) {
      warp = {deformation_[k], start};
      const core::TemplateAlignResult result =
          templates_[k].align(frame_, warp, level, align, workspace_);
      ok = result.converged && result.ncc >= options_.min_ncc &&
           (warp.b - predicted_uv[k]).norm() <= options_.max_offset_px;
    }
    if (!ok) continue;
    deformation_[k] = warp.A;
    found[k] = warp.b;
    du.push_back(warp.b.x() - predicted_uv[k].x());
    dv.push_back(warp.b.y() - predicted_uv[k].y());
  }
  if (!du.empty()) {  // the held object's offset from its plan changes slowly
    offset_ = Eigen::Vector2d(core::median(du, core::EvenMedian::upper),
                              core::median(dv, core::EvenMedian::upper));
  }
  return found;
}

}  // namespace gv2r::hw
