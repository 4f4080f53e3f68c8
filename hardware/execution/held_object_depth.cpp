#include "hardware/execution/held_object_depth.hpp"

#include <algorithm>
#include <cmath>

#include "core/common/statistics.hpp"

namespace gv2r::hw {

std::optional<HeldObjectDepth> measure_held_object_depth(
    const cv::Mat& depth_m, const core::Intrinsics& K,
    const std::vector<Eigen::Vector3d>& expected_p_camera, const HeldObjectDepthOptions& options,
    const std::vector<std::optional<Eigen::Vector2d>>* observed_uv) {
  CV_Assert(depth_m.type() == CV_32F);
  CV_Assert(!observed_uv || observed_uv->size() == expected_p_camera.size());
  std::vector<double> differences, window;
  const int r = options.window_radius_px;
  for (size_t k = 0; k < expected_p_camera.size(); ++k) {
    const Eigen::Vector3d& p = expected_p_camera[k];
    if (!(p.z() > 0.0)) continue;
    if (observed_uv && !(*observed_uv)[k]) continue;
    const Eigen::Vector2d uv = observed_uv ? *(*observed_uv)[k] : K.project(p);
    const int u0 = static_cast<int>(std::lround(uv.x())),
              v0 = static_cast<int>(std::lround(uv.y()));
    if (u0 - r < 0 || v0 - r < 0 || u0 + r >= depth_m.cols || v0 + r >= depth_m.rows) continue;
    window.clear();
    for (int v = v0 - r; v <= v0 + r; ++v)
      for (int u = u0 - r; u <= u0 + r; ++u) {
        const float d = depth_m.at<float>(v, u);
        if (std::isfinite(d) && d > 0.0f) window.push_back(d);
      }
    if (window.empty()) continue;
    const double difference = core::median(window, core::EvenMedian::mean) - p.z();
    if (std::fabs(difference) <= options.gate_m) differences.push_back(difference);
  }
  if (static_cast<int>(differences.size()) < std::max(1, options.min_anchors)) return std::nullopt;
  HeldObjectDepth out;
  out.anchors_used = static_cast<int>(differences.size());
  out.depth_error_m = core::median(differences, core::EvenMedian::mean);
  return out;
}

}  // namespace gv2r::hw
