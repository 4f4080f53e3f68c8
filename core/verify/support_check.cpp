#include "core/verify/support_check.hpp"

#include <algorithm>
#include <cmath>

#include "core/common/text_format.hpp"
#include "core/geometry/support_plane.hpp"

namespace gv2r::core {
namespace {

constexpr int kMaxObjectPoints = 2000;
constexpr int kMinObjectPoints = 30;
constexpr double kLowQuantile = 0.1;
// The object stands on the plane when its lowest tenth is at most this high: the points are the
// visible surface, whose lowest tenth sits above the object's base.
constexpr double kRestingBand_m = 0.05;

std::vector<Eigen::Vector3d> object_points_of(const SceneBundle& scene, const cv::Mat& mask) {
  const int pixels = std::max(1, cv::countNonZero(mask));
  const int step = std::max(1, static_cast<int>(std::sqrt(pixels / double(kMaxObjectPoints))));
  std::vector<Eigen::Vector3d> points;
  for (int y = 0; y < mask.rows; y += step)
    for (int x = 0; x < mask.cols; x += step) {
      const float z = scene.depth_m.at<float>(y, x);
      if (mask.at<uchar>(y, x) && z > 0) points.push_back(scene.intrinsics.back_project(x, y, z));
    }
  return points;
}

}  // namespace

std::optional<SupportCheck> SupportCheck::from_scene(const SceneBundle& scene,
                                                     const cv::Mat& object_mask) {
  const auto plane = fit_support_plane(scene, object_mask);
  if (!plane) return std::nullopt;
  std::vector<Eigen::Vector3d> points = object_points_of(scene, object_mask);
  if (static_cast<int>(points.size()) < kMinObjectPoints) return std::nullopt;
  return SupportCheck(std::move(points), *plane);
}

SupportCheck::SupportCheck(std::vector<Eigen::Vector3d> object_points, const Plane& support)
    : object_points_(std::move(object_points)), support_(support) {}

double SupportCheck::low_quantile_height(const Pose& motion) const {
  std::vector<double> heights;
  heights.reserve(object_points_.size());
  for (const Eigen::Vector3d& p : object_points_)
    heights.push_back(support_.signed_distance(motion * p));
  const auto at = heights.begin() + static_cast<long>(kLowQuantile * (heights.size() - 1));
  std::nth_element(heights.begin(), at, heights.end());
  return *at;
}

std::optional<std::string> SupportCheck::violation(const CandidateResult& candidate,
                                                   double max_penetration_m) const {
  if (object_points_.empty()) return std::nullopt;
  // An object standing on the plane cannot move down at all; one above it (on a shelf, or held)
  // can move down to the plane.
  const double start = low_quantile_height(Pose::Identity());
  const double floor = start <= kRestingBand_m ? start : 0.0;
  for (size_t t = 0; t < candidate.frames.size(); ++t) {
    const FrameEstimate& frame = candidate.frames[t];
    if (!frame.valid) continue;
    const double depth_below = floor - low_quantile_height(frame.dT_camera);
    if (depth_below > max_penetration_m)
      return "implausible motion: frame " + std::to_string(t) +
             format_numbers(
                 " moves the object %.0f mm into its support plane (more than "
                 "verify.max_support_penetration_mm %.0f)",
                 depth_below * 1000.0, max_penetration_m * 1000.0);
  }
  return std::nullopt;
}

}  // namespace gv2r::core
