#pragma once
// RealSense D435-like depth degradation (the Intel RealSense D400-series datasheet): Gaussian noise
// with RMS = Z^2 * subpixel / (f_px * B), quantisation, holes at depth silhouettes, and the range
// limits of the device. Each effect can be switched off.

#include <opencv2/core.hpp>

#include "core/common/random.hpp"

namespace gv2r::sim {

struct DepthNoiseOptions {
  bool noise = true;              ///< Z^2 Gaussian noise
  double subpixel_px = 0.08;      ///< disparity RMS in pixels (0.05-0.1 textured surfaces)
  double baseline_m = 0.05;       ///< D435 stereo baseline
  double focal_px = 383.0;        ///< depth imager focal length at 640x480
  double quantisation_m = 0.001;  ///< 0 disables rounding
  bool holes = true;              ///< invalid pixels along depth silhouettes
  double hole_jump_m = 0.01;      ///< a depth step above this within 3x3 is a silhouette
  double hole_probability = 0.6;  ///< chance that a silhouette pixel is invalid
  double min_range_m = 0.11;      ///< nearer is invalid (D435 minimum range)
  double max_range_m = 6.0;       ///< farther is invalid
  bool operator==(const DepthNoiseOptions&) const = default;
};

/// RMS depth error (metres) at depth z_m.
double depth_noise_rms_m(double z_m, const DepthNoiseOptions& options);

/// Returns a degraded copy of `depth_m` (CV_32F metres, 0 = invalid); deterministic in the
/// state of `random`.
cv::Mat apply_depth_noise(const cv::Mat& depth_m, const DepthNoiseOptions& options,
                          core::Random& random);

}  // namespace gv2r::sim
