#include "core/tracking/dense_flow.hpp"

#include <algorithm>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "core/common/error.hpp"

namespace gv2r::core {
namespace {

int preset_id(const std::string& preset) {
  if (preset == "ultrafast") return cv::DISOpticalFlow::PRESET_ULTRAFAST;
  if (preset == "fast") return cv::DISOpticalFlow::PRESET_FAST;
  if (preset == "medium") return cv::DISOpticalFlow::PRESET_MEDIUM;
  throw InputError("tracking.dis_preset: '" + preset +
                   "' is not a DIS preset (ultrafast | fast | medium)");
}

void to_gray(const cv::Mat& image, cv::Mat& gray) {
  if (image.type() == CV_8UC3) {
    // Into a fresh buffer: `gray` may still share a caller's gray image from an earlier call.
    cv::Mat converted;
    cv::cvtColor(image, converted, cv::COLOR_BGR2GRAY);
    gray = converted;
  } else if (image.type() == CV_8UC1) {
    gray = image;
  } else {
    throw std::invalid_argument("DenseFlow: images must be CV_8UC1 or CV_8UC3");
  }
}

}  // namespace

DenseFlow::DenseFlow(const std::string& preset)
    : dis_(cv::DISOpticalFlow::create(preset_id(preset))) {}

void DenseFlow::compute(const cv::Mat& from, const cv::Mat& to, cv::Mat& flow) {
  if (from.size() != to.size()) throw std::invalid_argument("DenseFlow: images differ in size");
  to_gray(from, from_gray_);
  to_gray(to, to_gray_);
  dis_->calc(from_gray_, to_gray_, flow);
}

cv::Mat dense_flow(const cv::Mat& from, const cv::Mat& to, const std::string& preset) {
  DenseFlow engine(preset);
  cv::Mat flow;
  engine.compute(from, to, flow);
  return flow;
}

Eigen::Vector2d sample_flow(const cv::Mat& flow, const Eigen::Vector2d& uv) {
  const double u = std::clamp(uv.x(), 0.0, flow.cols - 1.0);
  const double v = std::clamp(uv.y(), 0.0, flow.rows - 1.0);
  const int x0 = static_cast<int>(u), y0 = static_cast<int>(v);
  const int x1 = std::min(x0 + 1, flow.cols - 1), y1 = std::min(y0 + 1, flow.rows - 1);
  const double ax = u - x0, ay = v - y0;
  const cv::Vec2f f00 = flow.at<cv::Vec2f>(y0, x0), f01 = flow.at<cv::Vec2f>(y0, x1);
  const cv::Vec2f f10 = flow.at<cv::Vec2f>(y1, x0), f11 = flow.at<cv::Vec2f>(y1, x1);
  Eigen::Vector2d result;
  for (int c = 0; c < 2; ++c)
    result[c] =
        (1 - ay) * ((1 - ax) * f00[c] + ax * f01[c]) + ay * ((1 - ax) * f10[c] + ax * f11[c]);
  return result;
}

}  // namespace gv2r::core
