#include "core/trajectory/depth_compensation.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/common/error.hpp"
#include "core/common/statistics.hpp"

namespace gv2r::core {
namespace {

bool valid_depth(std::optional<double> d) { return d && std::isfinite(*d) && *d > 0.0; }

}  // namespace

DepthCompensationParams DepthCompensationParams::from_config(const Config& config) {
  DepthCompensationParams p;
  p.gain = config.get<double>("depth_compensation.gain");
  p.max_correction_m = config.get<double>("depth_compensation.max_correction_m");
  p.oppose_measured_error = config.get<bool>("depth_compensation.oppose_measured_error");
  require_input(p.gain >= 0.0, "config: depth_compensation.gain must be >= 0");
  require_input(p.max_correction_m >= 0.0,
                "config: depth_compensation.max_correction_m must be >= 0");
  return p;
}

double expected_depth(const Pose& T_base_camera, const Eigen::Vector3d& p_base) {
  return (T_base_camera.inverse() * p_base).z();
}

DepthCorrection compensate_depth(const Pose& T_base_tcp_nominal,
                                 std::optional<double> measured_depth_m, double expected_depth_m,
                                 const Pose& T_base_camera, const DepthCompensationParams& params) {
  DepthCorrection out;
  out.T_base_cmd = T_base_tcp_nominal;
  if (!valid_depth(measured_depth_m) || !std::isfinite(expected_depth_m)) return out;
  out.depth_error_m = *measured_depth_m - expected_depth_m;
  const double sign = params.oppose_measured_error ? -1.0 : 1.0;
  out.correction_m = sign * std::clamp(params.gain * out.depth_error_m, -params.max_correction_m,
                                       params.max_correction_m);
  const Eigen::Vector3d r_base = T_base_camera.linear() * Eigen::Vector3d::UnitZ();
  out.T_base_cmd.translation() += out.correction_m * r_base;
  out.applied = true;
  return out;
}

std::optional<double> median_valid_depth(const cv::Mat& depth_m, const cv::Mat& mask,
                                         int min_valid_pixels) {
  CV_Assert(depth_m.type() == CV_32F);
  CV_Assert(mask.empty() || (mask.type() == CV_8U && mask.size() == depth_m.size()));
  std::vector<float> values;
  for (int v = 0; v < depth_m.rows; ++v) {
    const float* row = depth_m.ptr<float>(v);
    const uint8_t* mask_row = mask.empty() ? nullptr : mask.ptr<uint8_t>(v);
    for (int u = 0; u < depth_m.cols; ++u)
      if ((!mask_row || mask_row[u]) && std::isfinite(row[u]) && row[u] > 0.0f)
        values.push_back(row[u]);
  }
  if (values.empty() || static_cast<int>(values.size()) < min_valid_pixels) return std::nullopt;
  return median(values, EvenMedian::mean);
}

}  // namespace gv2r::core
