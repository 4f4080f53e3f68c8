#pragma once
// An anchor's depth from the valid depths around its pixel instead of the one depth at it. A
// depth sensor's single pixel is noisy (a D435 at 0.8 m: about 2.5 mm), and that noise goes
// straight into the anchor's 3D point and from there into every recovered pose; a plane fitted
// to a small window averages it down by the square root of the window's valid pixel count.

#include <opencv2/core.hpp>
#include <optional>

namespace gv2r::core {

/// Least fraction of the window's pixels that must keep a valid depth for an estimate.
inline constexpr double kMinLocalDepthFraction = 0.25;

/// The depth (metres) at pixel (u, v) of `depth_m` (CV_32F, 0 = hole) from the window_px x
/// window_px square centred on it (odd side; clipped at the image border): the valid depths
/// (> 0, and on `mask` when it is not empty) are fitted with a plane d = a + b du + c dv by
/// least squares; depths farther than 3 robust standard deviations (1.4826 x the median
/// absolute deviation, at least 0.5 mm) from the median, then from the fitted plane, are left
/// out and the plane refitted; the result is the plane at (u, v). A hole at (u, v) itself is
/// therefore fine. Under 6 valid depths (windows of 1 or 3 px) the median stands in for the
/// plane. nullopt when fewer than kMinLocalDepthFraction of the window's pixels (at least one)
/// keep a valid depth. window_px = 1 is the pixel's own depth.
std::optional<double> local_depth(const cv::Mat& depth_m, const cv::Mat& mask, int u, int v,
                                  int window_px);

/// How far from `depth` (metres, the anchor's own) the depths seen by a window_px x window_px
/// window centred on (u, v) lie once a slanted plane -- which an affine window alignment
/// follows -- is taken out: sqrt(mean squared residual of the valid depths (on `mask` when not
/// empty) about their least-squares plane + (plane at (u, v) - depth)^2). Large where the
/// window holds surfaces at several depths (leaves, an edge in front of a body): the point a
/// tracker of that window follows may lie anywhere among them. 0 with fewer than 6 valid depths.
double window_depth_spread(const cv::Mat& depth_m, const cv::Mat& mask, int u, int v, int window_px,
                           double depth);

}  // namespace gv2r::core
