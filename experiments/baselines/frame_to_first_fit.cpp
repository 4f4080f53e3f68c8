#include "experiments/baselines/frame_to_first_fit.hpp"

#include <cmath>
#include <stdexcept>

#include "core/geometry/rigid_fit.hpp"

namespace gv2r::exp {

std::vector<std::optional<Eigen::Vector3d>> lift_tracks(const core::Tracks& tracks, int t,
                                                        const cv::Mat& depth_m,
                                                        const core::Intrinsics& K,
                                                        double min_confidence) {
  std::vector<std::optional<Eigen::Vector3d>> points(static_cast<size_t>(tracks.anchors));
  for (int k = 0; k < tracks.anchors; ++k) {
    if (tracks.alpha(t, k) < min_confidence || tracks.alpha(t, k) <= 0.0) continue;
    const Eigen::Vector2d& uv = tracks.at(t, k);
    const int u = static_cast<int>(std::lround(uv.x()));
    const int v = static_cast<int>(std::lround(uv.y()));
    if (u < 0 || v < 0 || u >= depth_m.cols || v >= depth_m.rows) continue;
    const double z = depth_m.at<float>(v, u);
    if (z > 0.0) points[static_cast<size_t>(k)] = K.back_project(uv.x(), uv.y(), z);
  }
  return points;
}

FrameToFirstFit::FrameToFirstFit(const core::Intrinsics& K, int min_points)
    : K_(K), min_points_(min_points) {
  if (min_points < 3) throw std::invalid_argument("FrameToFirstFit: min_points must be >= 3");
}

core::FrameEstimate FrameToFirstFit::add(int t,
                                         const std::vector<std::optional<Eigen::Vector3d>>& points,
                                         const core::Tracks& tracks) {
  if (t == 0) first_ = points;
  if (points.size() != first_.size())
    throw std::invalid_argument("FrameToFirstFit::add: point count differs from frame 0");
  core::FrameEstimate estimate;
  estimate.t = t;
  std::vector<Eigen::Vector3d> from, to;
  std::vector<int> used;
  for (size_t k = 0; k < points.size(); ++k)
    if (first_[k] && points[k]) {
      from.push_back(*first_[k]);
      to.push_back(*points[k]);
      used.push_back(static_cast<int>(k));
    }
  if (static_cast<int>(from.size()) < min_points_) {
    estimate.invalid_reason = "only " + std::to_string(from.size()) +
                              " points lifted in both frame 0 and this frame (need " +
                              std::to_string(min_points_) + ")";
    return estimate;
  }
  const auto fit = core::fit_rigid_transform(from, to, {}, 1e-8);
  if (!fit) {
    estimate.invalid_reason = "lifted points are degenerate (collinear)";
    return estimate;
  }
  estimate.valid = true;
  estimate.dT_camera = t == 0 ? core::Pose::Identity() : fit->T;
  estimate.inliers = static_cast<int>(from.size());
  double error_sum = 0.0;
  int projected = 0;
  for (size_t i = 0; i < from.size(); ++i) {
    const Eigen::Vector3d p = estimate.dT_camera * from[i];
    if (p.z() <= 0.0) continue;
    error_sum += (K_.project(p) - tracks.at(t, used[i])).norm();
    ++projected;
  }
  estimate.reprojection_error_px = projected > 0 ? error_sum / projected : 0.0;
  return estimate;
}

}  // namespace gv2r::exp
