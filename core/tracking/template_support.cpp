#include "core/tracking/template_support.hpp"

#include <opencv2/imgproc.hpp>

namespace gv2r::core {
namespace {

// Pixels the mask loses at its outline.
constexpr int kMaskErosionPx = 2;

}  // namespace

cv::Mat lk_template_support(const cv::Mat& mask) {
  cv::Mat support;
  if (!mask.empty()) cv::erode(mask, support, cv::Mat(), {-1, -1}, kMaskErosionPx);
  return support;
}

}  // namespace gv2r::core
