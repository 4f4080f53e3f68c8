#pragma once
// A plane fitted robustly to 3D points: RANSAC over point triples, then a least-squares refit
// (smallest principal direction) on the consensus. Used to find the supporting table in a
// real depth image.

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

namespace gv2r::core {

/// The plane {p : normal . p + offset = 0}, |normal| = 1.
struct Plane {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double offset = 0.0;
  double signed_distance(const Eigen::Vector3d& p) const { return normal.dot(p) + offset; }
};

struct PlaneFit {
  Plane plane;
  int inliers = 0;  ///< points within the threshold of the refitted plane
};

/// Fits a plane to `points`: `iterations` random triples (seeded, deterministic), the one with
/// most points within `inlier_threshold_m` is refitted by least squares on those points.
/// Returns nullopt when fewer than 3 points are given or no triple spans a plane.
std::optional<PlaneFit> fit_plane_ransac(const std::vector<Eigen::Vector3d>& points,
                                         double inlier_threshold_m, int iterations = 200,
                                         uint64_t seed = 1);

}  // namespace gv2r::core
