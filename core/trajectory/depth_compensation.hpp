#pragma once
// Phase 5: bounded single-axis depth compensation around the nominal TCP trajectory.
//   e_d    = d_rs - d_exp                       (measured minus expected depth, metres)
//   r_base = R_base_camera [0 0 1]^T            (camera depth axis in the base frame)
//   p_cmd  = p_nominal + s clip(lambda_d e_d, -d_max, d_max) r_base
// with s = +1 as the paper writes it, which is right when d_rs is read on a region that does
// not move with the TCP (e.g. the object before it is grasped: the TCP goes to the measured
// depth). When d_rs is read on the HELD object it moves with the TCP, and "+" would push the
// TCP further along the error (positive feedback: a steady bias b settles at b / (1 - lambda_d)
// instead of b / (1 + lambda_d), and only d_max bounds it for lambda_d >= 1); there s = -1, the
// correction opposes the measured excess (`oppose_measured_error`, default true, as the
// executor measures the held object). The orientation is never changed; without a valid depth
// measurement the correction is zero. d_exp is the camera-frame depth of the nominal TCP position,
// d_rs the median valid depth of the object mask or grasp-neighbourhood region.

#include <opencv2/core.hpp>
#include <optional>

#include "core/config/config.hpp"
#include "core/geometry/pose.hpp"

namespace gv2r::core {

struct DepthCompensationParams {
  double gain = 0.4;                ///< lambda_d (paper: 0.3-0.5)
  double max_correction_m = 0.008;  ///< d_max (paper: 0.005-0.01 m)
  /// s = -1 (true: d_rs measured on the held object) or +1 (false: the paper's literal sign).
  bool oppose_measured_error = true;
  /// Reads the `depth_compensation` section. Throws InputError when gain < 0 or d_max < 0.
  static DepthCompensationParams from_config(const Config& config);
  /// Member-wise (the defaults test compares from_config(defaults) with X{}).
  bool operator==(const DepthCompensationParams&) const = default;
};

struct DepthCorrection {
  Pose T_base_cmd = Pose::Identity();  ///< commanded TCP pose (nominal orientation)
  double depth_error_m = 0.0;          ///< e_d (0 when no measurement)
  double correction_m = 0.0;           ///< the signed step along r_base (s clip(...))
  bool applied = false;                ///< false when there was no valid measurement
};

/// Camera-frame depth (z) of a base-frame point: d_exp of the law.
double expected_depth(const Pose& T_base_camera, const Eigen::Vector3d& p_base);

/// The pure law. `measured_depth_m` is d_rs (nullopt, non-finite or <= 0: no valid depth ->
/// zero correction); `expected_depth_m` is d_exp.
DepthCorrection compensate_depth(const Pose& T_base_tcp_nominal,
                                 std::optional<double> measured_depth_m, double expected_depth_m,
                                 const Pose& T_base_camera, const DepthCompensationParams& params);

/// Median of the valid (finite, > 0) depths of `depth_m` (CV_32F metres) under `mask` (CV_8U,
/// nonzero = use; empty = whole image), the mean of the two middle values for an even count
/// (core/common/statistics.hpp); nullopt with fewer than `min_valid_pixels` of them.
std::optional<double> median_valid_depth(const cv::Mat& depth_m, const cv::Mat& mask,
                                         int min_valid_pixels = 1);

}  // namespace gv2r::core
