#include "experiments/baselines/depth_alignment.hpp"

#include <algorithm>
#include <limits>
#include <vector>

#include "core/common/error.hpp"
#include "core/common/statistics.hpp"

namespace gv2r::exp {

cv::Mat DepthMap::apply(const cv::Mat& estimated) const {
  cv::Mat metric(estimated.size(), CV_32F, cv::Scalar(0));
  for (int v = 0; v < estimated.rows; ++v) {
    const float* in = estimated.ptr<float>(v);
    float* out = metric.ptr<float>(v);
    for (int u = 0; u < estimated.cols; ++u)
      if (in[u] > 0.0f) out[u] = static_cast<float>(std::max(0.0, metres(in[u])));
  }
  return metric;
}

Eigen::Vector2i mask_median_pixel(const cv::Mat& mask) {
  std::vector<double> us, vs;
  for (int v = 0; v < mask.rows; ++v) {
    const uchar* m = mask.ptr<uchar>(v);
    for (int u = 0; u < mask.cols; ++u)
      if (m[u]) {
        us.push_back(u);
        vs.push_back(v);
      }
  }
  core::require_input(!us.empty(), "depth alignment: the object mask is empty");
  const Eigen::Vector2i median(static_cast<int>(core::median(us, core::EvenMedian::upper)),
                               static_cast<int>(core::median(vs, core::EvenMedian::upper)));
  if (mask.at<uchar>(median.y(), median.x())) return median;
  Eigen::Vector2i nearest = median;
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < us.size(); ++i) {
    const double d = (Eigen::Vector2d(us[i], vs[i]) - median.cast<double>()).squaredNorm();
    if (d < best) {
      best = d;
      nearest = {static_cast<int>(us[i]), static_cast<int>(vs[i])};
    }
  }
  return nearest;
}

std::optional<DepthMap> fit_affine_depth(const cv::Mat& estimated, const cv::Mat& real_depth_m,
                                         const cv::Mat& mask, const Eigen::Vector2i& centre,
                                         int window_px, int min_pixels) {
  cv::Rect region(0, 0, estimated.cols, estimated.rows);
  if (window_px > 0) {
    const int half = window_px / 2;
    region &= cv::Rect(centre.x() - half, centre.y() - half, window_px, window_px);
  }
  // Normal equations of min sum (alpha d + beta - z)^2, accumulated around the mean of d for
  // conditioning (the estimated values may be large raw units).
  std::vector<std::pair<double, double>> pairs;  // (estimated, real metres)
  for (int v = region.y; v < region.y + region.height; ++v)
    for (int u = region.x; u < region.x + region.width; ++u) {
      const double d = estimated.at<float>(v, u);
      const double z = real_depth_m.at<float>(v, u);
      if (mask.at<uchar>(v, u) && d > 0.0 && z > 0.0) pairs.emplace_back(d, z);
    }
  if (static_cast<int>(pairs.size()) < std::max(2, min_pixels)) return std::nullopt;
  double mean_d = 0.0, mean_z = 0.0;
  for (const auto& [d, z] : pairs) {
    mean_d += d;
    mean_z += z;
  }
  mean_d /= static_cast<double>(pairs.size());
  mean_z /= static_cast<double>(pairs.size());
  double sdd = 0.0, sdz = 0.0;
  for (const auto& [d, z] : pairs) {
    sdd += (d - mean_d) * (d - mean_d);
    sdz += (d - mean_d) * (z - mean_z);
  }
  if (!(sdd > 0.0)) return std::nullopt;
  DepthMap map;
  map.alpha = sdz / sdd;
  map.beta = mean_z - map.alpha * mean_d;
  map.pixels = static_cast<int>(pairs.size());
  if (!(map.alpha > 0.0)) return std::nullopt;
  return map;
}

std::optional<DepthMap> fit_median_scale(const cv::Mat& estimated, const cv::Mat& real_depth_m,
                                         const cv::Mat& mask) {
  std::vector<double> est_values, real_values;
  for (int v = 0; v < mask.rows; ++v) {
    const uchar* m = mask.ptr<uchar>(v);
    const float* d = estimated.ptr<float>(v);
    const float* z = real_depth_m.ptr<float>(v);
    for (int u = 0; u < mask.cols; ++u)
      if (m[u] && d[u] > 0.0f && z[u] > 0.0f) {
        est_values.push_back(d[u]);
        real_values.push_back(z[u]);
      }
  }
  if (est_values.empty()) return std::nullopt;
  DepthMap map;
  map.alpha = core::median(real_values, core::EvenMedian::upper) /
              core::median(est_values, core::EvenMedian::upper);
  map.beta = 0.0;
  map.pixels = static_cast<int>(est_values.size());
  return map;
}

}  // namespace gv2r::exp
