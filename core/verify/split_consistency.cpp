#include "core/verify/split_consistency.hpp"

#include <cmath>

#include "core/geometry/principal_axes.hpp"
#include "core/verify/pnp_solver.hpp"
#include "core/verify/pose_uncertainty.hpp"

namespace gv2r::core {
namespace {

constexpr int kRefineIterations = 20;

struct Half {
  std::vector<Eigen::Vector3d> points;
  std::vector<Eigen::Vector2d> pixels;
  std::vector<double> spreads;
};

/// The correspondences on either side of the plane through the centroid normal to the
/// points' direction of largest spread.
std::pair<Half, Half> split(const std::vector<Eigen::Vector3d>& points,
                            const std::vector<Eigen::Vector2d>& pixels,
                            const std::vector<double>& spreads) {
  const PrincipalAxes principal = principal_axes(points);
  const Eigen::Vector3d& c = principal.mean;
  const Eigen::Vector3d axis = principal.axes.col(2);
  std::pair<Half, Half> halves;
  for (size_t i = 0; i < points.size(); ++i) {
    Half& h = (points[i] - c).dot(axis) < 0 ? halves.first : halves.second;
    h.points.push_back(points[i]);
    h.pixels.push_back(pixels[i]);
    if (!spreads.empty()) h.spreads.push_back(spreads[i]);
  }
  return halves;
}

}  // namespace

SplitConsistency split_consistency(const Intrinsics& K, const Pose& T,
                                   const std::vector<Eigen::Vector3d>& points,
                                   const std::vector<Eigen::Vector2d>& pixels,
                                   double noise_floor_px,
                                   const std::vector<double>& depth_spread_m) {
  SplitConsistency result;
  const auto [a, b] = split(points, pixels, depth_spread_m);
  if (static_cast<int>(a.points.size()) < kMinPointsPerHalf ||
      static_cast<int>(b.points.size()) < kMinPointsPerHalf)
    return result;
  const Pose Ta = refine_pose(K, T, a.points, a.pixels, kRefineIterations);
  const Pose Tb = refine_pose(K, T, b.points, b.pixels, kRefineIterations);
  const PoseUncertainty ua = pose_uncertainty(K, Ta, a.points, a.pixels, noise_floor_px, a.spreads);
  const PoseUncertainty ub = pose_uncertainty(K, Tb, b.points, b.pixels, noise_floor_px, b.spreads);
  if (!ua.determined || !ub.determined) return result;
  const Eigen::Vector3d c = centroid_of(points);
  result.tested = true;
  result.rotation_deg = rotation_distance(Ta, Tb) * 180.0 / M_PI;
  result.translation_mm = (Ta * c - Tb * c).norm() * 1000.0;
  result.rotation_z = result.rotation_deg / std::hypot(ua.rotation_std_deg, ub.rotation_std_deg);
  result.translation_z =
      result.translation_mm / std::hypot(ua.translation_std_mm, ub.translation_std_mm);
  return result;
}

}  // namespace gv2r::core
