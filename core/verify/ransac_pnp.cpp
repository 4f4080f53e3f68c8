#include "core/verify/ransac_pnp.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <random>

#include "core/verify/p3p.hpp"

namespace gv2r::core {
namespace {

constexpr int kSampleSize = 3;

struct Score {
  int inliers = 0;
  double squared_error = std::numeric_limits<double>::infinity();
  bool better_than(const Score& other) const {
    return inliers > other.inliers ||
           (inliers == other.inliers && squared_error < other.squared_error);
  }
};

// Inlier count and summed squared inlier error of T; stops early once it cannot reach `best`.
Score score(const Intrinsics& K, const Pose& T, const std::vector<Eigen::Vector3d>& points,
            const std::vector<Eigen::Vector2d>& pixels, double threshold2, const Score& best) {
  Score s;
  s.squared_error = 0.0;
  const Eigen::Matrix3d R = T.linear();
  const Eigen::Vector3d t = T.translation();
  const int n = static_cast<int>(points.size());
  for (int i = 0; i < n; ++i) {
    if (s.inliers + (n - i) < best.inliers) return s;  // cannot win any more
    const Eigen::Vector3d p = R * points[static_cast<size_t>(i)] + t;
    if (p.z() <= 1e-6) continue;
    const double iz = 1.0 / p.z();
    const double du = K.fx * p.x() * iz + K.cx - pixels[static_cast<size_t>(i)].x();
    const double dv = K.fy * p.y() * iz + K.cy - pixels[static_cast<size_t>(i)].y();
    const double e2 = du * du + dv * dv;
    if (e2 < threshold2) {
      ++s.inliers;
      s.squared_error += e2;
    }
  }
  return s;
}

}  // namespace

int ransac_iterations_needed(double inlier_ratio, int sample_size, double confidence,
                             int max_iterations) {
  if (inlier_ratio >= 1.0) return std::min(1, max_iterations);
  if (inlier_ratio <= 0.0) return max_iterations;
  const double all_inlier = std::pow(inlier_ratio, sample_size);
  const double denominator = std::log1p(-all_inlier);
  if (!(denominator < 0.0)) return max_iterations;
  const double needed = std::ceil(std::log1p(-confidence) / denominator);
  return needed >= max_iterations ? max_iterations : std::max(1, static_cast<int>(needed));
}

RansacPnpResult ransac_pnp(const Intrinsics& K, const std::vector<Eigen::Vector3d>& points,
                           const std::vector<Eigen::Vector2d>& pixels,
                           const RansacPnpOptions& options, const Pose* initial) {
  RansacPnpResult result;
  const int n = static_cast<int>(points.size());
  if (n < 4 || pixels.size() != points.size()) return result;
  const double threshold2 = options.inlier_threshold_px * options.inlier_threshold_px;

  Score best;
  best.inliers = 0;
  Pose best_pose = Pose::Identity();
  if (initial) {
    best = score(K, *initial, points, pixels, threshold2, Score{});
    best_pose = *initial;
  }
  auto needed = [&] {
    const int floor = std::min(std::max(best.inliers, options.min_useful_inliers), n);
    return ransac_iterations_needed(static_cast<double>(floor) / n, kSampleSize, options.confidence,
                                    options.max_iterations);
  };
  int limit = needed();

  std::mt19937_64 rng(options.seed);
  std::uniform_int_distribution<int> pick(0, n - 1);
  std::array<Eigen::Vector3d, 3> sample_points, sample_bearings;
  std::array<Pose, 4> hypotheses;
  int it = 0;
  for (; it < limit; ++it) {
    int index[kSampleSize];
    for (int s = 0; s < kSampleSize; ++s) {
      bool fresh;
      do {
        index[s] = pick(rng);
        fresh = true;
        for (int r = 0; r < s; ++r) fresh = fresh && index[r] != index[s];
      } while (!fresh);
      const Eigen::Vector2d& q = pixels[static_cast<size_t>(index[s])];
      sample_points[static_cast<size_t>(s)] = points[static_cast<size_t>(index[s])];
      sample_bearings[static_cast<size_t>(s)] =
          Eigen::Vector3d((q.x() - K.cx) / K.fx, (q.y() - K.cy) / K.fy, 1.0).normalized();
    }
    const int solutions = solve_p3p(sample_points, sample_bearings, hypotheses);
    bool improved = false;
    for (int h = 0; h < solutions; ++h) {
      const Pose& T = hypotheses[static_cast<size_t>(h)];
      const Score s = score(K, T, points, pixels, threshold2, best);
      if (s.better_than(best)) {
        best = s;
        best_pose = T;
        improved = true;
      }
    }
    if (improved) limit = needed();
  }
  result.iterations = it;
  if (best.inliers < 4) return result;
  result.found = true;
  result.dT_camera = best_pose;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d p = best_pose * points[static_cast<size_t>(i)];
    if (p.z() > 1e-6 && (K.project(p) - pixels[static_cast<size_t>(i)]).squaredNorm() < threshold2)
      result.inliers.push_back(i);
  }
  return result;
}

}  // namespace gv2r::core
