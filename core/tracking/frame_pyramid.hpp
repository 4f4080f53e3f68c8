#pragma once
// One frame prepared for tracking: its grayscale image pyramid, built once and reused for the
// forward pass into the frame, the backward pass out of it, the forward pass to the next frame
// and template alignment.

#include <opencv2/core.hpp>
#include <vector>

namespace gv2r::core {

/// Coarse levels are computed on first use (a frame whose anchors move little never needs
/// them), so a pyramid is not safe to share between threads.
class FramePyramid {
 public:
  /// (Re)builds from a CV_8UC3 BGR or CV_8UC1 image, reusing this object's buffers when the
  /// size is unchanged. Up to `max_level` coarse levels exist above full resolution, fewer
  /// when a level would become smaller than `window_px` on a side.
  void build(const cv::Mat& image, int window_px, int max_level);

  /// CV_8UC1 level l (0 <= l <= max_level()); level 0 is full resolution and level-l pixel
  /// x_l = x_0 / 2^l (pixel centres at integers, as cv::pyrDown).
  const cv::Mat& level(int l) const;
  int max_level() const { return max_level_; }
  cv::Size size() const { return levels_.empty() ? cv::Size() : levels_[0].size(); }

 private:
  mutable std::vector<cv::Mat> levels_;
  mutable int built_ = -1;  // levels 0..built_ are current
  int max_level_ = -1;
};

}  // namespace gv2r::core
