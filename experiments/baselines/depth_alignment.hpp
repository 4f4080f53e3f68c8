#pragma once
// Calibration of an estimated (monocular) depth video against the real first depth frame, the
// two ways the peer systems do it: RIGVid's ONE affine fit
// alpha * d + beta by least squares on a window at the mask median, NovaFlow's ONE median
// scale. The map found on frame 0 is applied to every frame of the video.

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <optional>

namespace gv2r::exp {

/// metres = alpha * estimated + beta (estimated in the depth video's arbitrary units).
struct DepthMap {
  double alpha = 1.0;
  double beta = 0.0;
  int pixels = 0;  ///< depth pairs the map was fitted on

  double metres(double estimated) const { return alpha * estimated + beta; }
  /// The metric depth image (CV_32F metres) of an estimated frame; invalid (0) estimated
  /// pixels and non-positive results stay 0.
  cv::Mat apply(const cv::Mat& estimated) const;
};

/// The "mask median" pixel: (median u, median v) of the mask's pixels (each the upper middle
/// value for an even count, so a pixel coordinate), or the nearest mask pixel when that point
/// lies outside the mask (a concave mask). Throws core::InputError when the mask is empty.
Eigen::Vector2i mask_median_pixel(const cv::Mat& mask);

/// RIGVid's alignment: least-squares alpha, beta over the pixels of the `window_px` x
/// `window_px` window centred at `centre` that are inside `mask` and valid in both images
/// (window_px == 0: the whole mask, a more robust variant). `estimated` CV_32F raw units,
/// `real_depth_m` CV_32F metres, `mask` CV_8U. Nullopt when fewer than `min_pixels` pairs
/// remain, the estimated values are constant there, or alpha <= 0 (depth would invert).
std::optional<DepthMap> fit_affine_depth(const cv::Mat& estimated, const cv::Mat& real_depth_m,
                                         const cv::Mat& mask, const Eigen::Vector2i& centre,
                                         int window_px, int min_pixels);

/// NovaFlow's calibration: alpha = median(real depth in mask) / median(estimated depth in
/// mask) over pixels valid in both (upper middle values for an even count), beta = 0. Nullopt
/// when no pixel is valid in both.
std::optional<DepthMap> fit_median_scale(const cv::Mat& estimated, const cv::Mat& real_depth_m,
                                         const cv::Mat& mask);

}  // namespace gv2r::exp
