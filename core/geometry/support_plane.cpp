#include "core/geometry/support_plane.hpp"

#include <vector>

namespace gv2r::core {

std::optional<Plane> fit_support_plane(const SceneBundle& scene, const cv::Mat& exclude,
                                       double band) {
  const int rows = scene.depth_m.rows, cols = scene.depth_m.cols;
  const int first_row = static_cast<int>(rows * (1.0 - band));
  // A grid of about 320 columns is plenty for a plane and keeps RANSAC fast.
  const int step = std::max(1, cols / 320);
  std::vector<Eigen::Vector3d> points;
  for (int y = first_row; y < rows; y += step)
    for (int x = 0; x < cols; x += step) {
      const float z = scene.depth_m.at<float>(y, x);
      if (!(z > 0) || (!exclude.empty() && exclude.at<uchar>(y, x))) continue;
      points.push_back(scene.intrinsics.back_project(x, y, z));
    }
  if (points.size() < 100) return std::nullopt;
  const auto fit = fit_plane_ransac(points, 0.006, 300, 7);
  if (!fit || fit->inliers * 3 < static_cast<int>(points.size())) return std::nullopt;
  Plane plane = fit->plane;
  if (plane.normal.y() > 0) {
    plane.normal = -plane.normal;
    plane.offset = -plane.offset;
  }
  return plane;
}

}  // namespace gv2r::core
