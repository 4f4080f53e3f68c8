#include "core/geometry/plane_fit.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <random>

namespace gv2r::core {
namespace {

std::optional<Plane> plane_through(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                   const Eigen::Vector3d& c) {
  const Eigen::Vector3d n = (b - a).cross(c - a);
  const double length = n.norm();
  if (!(length > 1e-12)) return std::nullopt;
  Plane plane;
  plane.normal = n / length;
  plane.offset = -plane.normal.dot(a);
  return plane;
}

int count_within(const std::vector<Eigen::Vector3d>& points, const Plane& plane, double threshold) {
  int count = 0;
  for (const auto& p : points) count += std::abs(plane.signed_distance(p)) <= threshold;
  return count;
}

Plane least_squares_plane(const std::vector<Eigen::Vector3d>& points, const Plane& guess,
                          double threshold) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  int n = 0;
  for (const auto& p : points)
    if (std::abs(guess.signed_distance(p)) <= threshold) {
      mean += p;
      ++n;
    }
  if (n < 3) return guess;
  mean /= n;
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const auto& p : points)
    if (std::abs(guess.signed_distance(p)) <= threshold)
      scatter += (p - mean) * (p - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(scatter);
  Plane plane;
  plane.normal = solver.eigenvectors().col(0).normalized();
  if (plane.normal.dot(guess.normal) < 0) plane.normal = -plane.normal;
  plane.offset = -plane.normal.dot(mean);
  return plane;
}

}  // namespace

std::optional<PlaneFit> fit_plane_ransac(const std::vector<Eigen::Vector3d>& points,
                                         double inlier_threshold_m, int iterations, uint64_t seed) {
  if (points.size() < 3) return std::nullopt;
  std::mt19937_64 random(seed);
  std::uniform_int_distribution<size_t> pick(0, points.size() - 1);
  std::optional<Plane> best;
  int best_count = -1;
  for (int i = 0; i < iterations; ++i) {
    const auto plane =
        plane_through(points[pick(random)], points[pick(random)], points[pick(random)]);
    if (!plane) continue;
    const int count = count_within(points, *plane, inlier_threshold_m);
    if (count > best_count) {
      best_count = count;
      best = plane;
    }
  }
  if (!best) return std::nullopt;
  PlaneFit fit;
  fit.plane = least_squares_plane(points, *best, inlier_threshold_m);
  fit.inliers = count_within(points, fit.plane, inlier_threshold_m);
  return fit;
}

}  // namespace gv2r::core
