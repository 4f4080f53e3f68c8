#include "core/tracking/frame_pyramid.hpp"

#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace gv2r::core {

void FramePyramid::build(const cv::Mat& image, int window_px, int max_level) {
  int levels = 1;
  for (cv::Size s = image.size(); levels <= max_level; ++levels) {
    s = cv::Size((s.width + 1) / 2, (s.height + 1) / 2);
    if (s.width < window_px || s.height < window_px) break;
  }
  if (levels_.size() < static_cast<size_t>(levels)) levels_.resize(static_cast<size_t>(levels));
  max_level_ = levels - 1;
  if (image.type() == CV_8UC3) {
    cv::cvtColor(image, levels_[0], cv::COLOR_BGR2GRAY);
  } else if (image.type() == CV_8UC1) {
    image.copyTo(levels_[0]);
  } else {
    throw std::invalid_argument("FramePyramid: image must be CV_8UC3 or CV_8UC1");
  }
  built_ = 0;
}

const cv::Mat& FramePyramid::level(int l) const {
  if (l < 0 || l > max_level_) throw std::out_of_range("FramePyramid: no such level");
  for (; built_ < l; ++built_)
    cv::pyrDown(levels_[static_cast<size_t>(built_)], levels_[static_cast<size_t>(built_) + 1]);
  return levels_[static_cast<size_t>(l)];
}

}  // namespace gv2r::core
