#include "core/anchors/anchor_overlay.hpp"

#include <functional>
#include <opencv2/imgproc.hpp>

namespace gv2r::core {

cv::Scalar part_colour(const std::string& part) {
  const size_t h = std::hash<std::string>{}(part);
  // Bright, saturated colours: hue from the hash, full saturation and value.
  cv::Mat hsv(1, 1, CV_8UC3, cv::Scalar(static_cast<double>(h % 180), 230, 255));
  cv::Mat bgr;
  cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
  const auto c = bgr.at<cv::Vec3b>(0, 0);
  return {static_cast<double>(c[0]), static_cast<double>(c[1]), static_cast<double>(c[2])};
}

cv::Mat draw_anchor_overlay(const cv::Mat& rgb_bgr, const AnchorSet& anchors) {
  cv::Mat out = rgb_bgr.clone();
  const int radius = std::max(3, out.cols / 160);
  for (const auto& a : anchors) {
    const cv::Point p(cvRound(a.uv.x()), cvRound(a.uv.y()));
    cv::circle(out, p, radius + 1, cv::Scalar(0, 0, 0), 2, cv::LINE_AA);
    cv::circle(out, p, radius, part_colour(a.part), cv::FILLED, cv::LINE_AA);
    cv::putText(out, std::to_string(a.id), p + cv::Point(radius + 2, -radius - 2),
                cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  }
  return out;
}

}  // namespace gv2r::core
