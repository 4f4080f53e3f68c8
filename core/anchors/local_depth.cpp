#include "core/anchors/local_depth.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <vector>

#include "core/common/statistics.hpp"

namespace gv2r::core {
namespace {

struct Sample {
  double du, dv, depth;
};

constexpr int kMinPlaneSamples = 6;     // a plane (3 unknowns) with as many again to spare
constexpr double kRejectSigmas = 3.0;   // outlier gate, robust standard deviations
constexpr double kMinSigmaM = 0.5e-3;   // gate floor: quantised depths can have a zero MAD
constexpr double kMadToSigma = 1.4826;  // MAD of a normal distribution -> its sigma

// Keeps the samples whose residual lies within the robust gate around the residuals' median.
std::vector<Sample> within_gate(const std::vector<Sample>& samples,
                                const std::vector<double>& residuals) {
  const double centre = median(residuals, EvenMedian::mean);
  std::vector<double> deviation(residuals.size());
  for (size_t i = 0; i < residuals.size(); ++i) deviation[i] = std::abs(residuals[i] - centre);
  const double sigma = std::max(kMadToSigma * median(deviation, EvenMedian::mean), kMinSigmaM);
  std::vector<Sample> kept;
  for (size_t i = 0; i < samples.size(); ++i)
    if (deviation[i] <= kRejectSigmas * sigma) kept.push_back(samples[i]);
  return kept;
}

// Least-squares plane d = a + b du + c dv; returns (a, b, c).
Eigen::Vector3d fit(const std::vector<Sample>& samples) {
  Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
  Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
  for (const auto& s : samples) {
    const Eigen::Vector3d x(1.0, s.du, s.dv);
    normal += x * x.transpose();
    rhs += x * s.depth;
  }
  return normal.ldlt().solve(rhs);
}

std::vector<double> residuals(const std::vector<Sample>& samples, const Eigen::Vector3d& plane) {
  std::vector<double> r;
  r.reserve(samples.size());
  for (const auto& s : samples)
    r.push_back(s.depth - (plane(0) + plane(1) * s.du + plane(2) * s.dv));
  return r;
}

// The valid depths (on `mask` when not empty) of the window centred on (u, v).
std::vector<Sample> window_samples(const cv::Mat& depth_m, const cv::Mat& mask, int u, int v,
                                   int window_px) {
  const int r = window_px / 2;
  std::vector<Sample> samples;
  for (int y = std::max(0, v - r); y <= std::min(depth_m.rows - 1, v + r); ++y)
    for (int x = std::max(0, u - r); x <= std::min(depth_m.cols - 1, u + r); ++x) {
      const float d = depth_m.at<float>(y, x);
      if (d > 0.0f && (mask.empty() || mask.at<uchar>(y, x)))
        samples.push_back({static_cast<double>(x - u), static_cast<double>(y - v), d});
    }
  return samples;
}

}  // namespace

std::optional<double> local_depth(const cv::Mat& depth_m, const cv::Mat& mask, int u, int v,
                                  int window_px) {
  const std::vector<Sample> samples = window_samples(depth_m, mask, u, v, window_px);
  const double needed = std::max(1.0, std::ceil(kMinLocalDepthFraction * window_px * window_px));
  if (static_cast<double>(samples.size()) < needed) return std::nullopt;
  std::vector<double> depths;
  for (const auto& s : samples) depths.push_back(s.depth);
  if (static_cast<int>(samples.size()) < kMinPlaneSamples) return median(depths, EvenMedian::mean);
  // First against the median (a depth edge or flying pixels pull a first plane fit), then
  // against the plane (a slanted surface spreads its depths around the median).
  std::vector<Sample> kept = within_gate(samples, depths);
  for (int pass = 0; pass < 2 && static_cast<int>(kept.size()) >= kMinPlaneSamples; ++pass) {
    const auto gated = within_gate(samples, residuals(samples, fit(kept)));
    if (static_cast<int>(gated.size()) < kMinPlaneSamples) break;
    kept = gated;
  }
  if (static_cast<int>(kept.size()) < kMinPlaneSamples) return median(depths, EvenMedian::mean);
  return fit(kept)(0);
}

double window_depth_spread(const cv::Mat& depth_m, const cv::Mat& mask, int u, int v, int window_px,
                           double depth) {
  const std::vector<Sample> samples = window_samples(depth_m, mask, u, v, window_px);
  if (static_cast<int>(samples.size()) < kMinPlaneSamples) return 0.0;
  const Eigen::Vector3d plane = fit(samples);
  double squares = 0.0;
  for (const double r : residuals(samples, plane)) squares += r * r;
  const double offset = plane(0) - depth;
  return std::sqrt(squares / static_cast<double>(samples.size()) + offset * offset);
}

}  // namespace gv2r::core
