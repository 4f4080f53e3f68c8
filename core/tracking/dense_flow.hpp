#pragma once
// Dense optical flow between two frames with OpenCV's DIS (cv::DISOpticalFlow): the flow source
// of the `dis` tracker and of the NovaFlow-style baseline.

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <opencv2/video/tracking.hpp>
#include <string>

namespace gv2r::core {

/// Owns one cv::DISOpticalFlow instance; reuse it across frames (it keeps its buffers).
/// Not thread-safe.
class DenseFlow {
 public:
  /// `preset`: "ultrafast" | "fast" | "medium"; throws InputError naming tracking.dis_preset
  /// otherwise.
  explicit DenseFlow(const std::string& preset = "medium");

  /// flow (CV_32FC2, pixels, size of the inputs) with from(x) ~ to(x + flow(x)). Inputs are
  /// CV_8UC1 or CV_8UC3 (BGR) images of one size.
  void compute(const cv::Mat& from, const cv::Mat& to, cv::Mat& flow);

 private:
  cv::Ptr<cv::DISOpticalFlow> dis_;
  cv::Mat from_gray_, to_gray_;
};

/// One-off dense flow from `from` to `to` (see DenseFlow::compute).
cv::Mat dense_flow(const cv::Mat& from, const cv::Mat& to, const std::string& preset = "medium");

/// The flow at a sub-pixel position (bilinear; positions are clamped into the image).
Eigen::Vector2d sample_flow(const cv::Mat& flow, const Eigen::Vector2d& uv);

}  // namespace gv2r::core
