#include "core/verify/pose_uncertainty.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/verify/reprojection_jacobian.hpp"

namespace gv2r::core {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

// Largest eigenvalue of a symmetric 3x3 matrix (0 for a non-finite one is never returned:
// the caller checks finiteness first).
double largest_eigenvalue(const Eigen::Matrix3d& m) {
  return Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(m, Eigen::EigenvaluesOnly)
      .eigenvalues()
      .maxCoeff();
}

PoseUncertainty undetermined(double noise_px) {
  PoseUncertainty u;
  u.noise_px = noise_px;
  u.rotation_std_deg = std::numeric_limits<double>::infinity();
  u.translation_std_mm = std::numeric_limits<double>::infinity();
  u.determined = false;
  return u;
}

// d Pi(K, T p0) / d z for p0 moved along its first-frame ray (p0(z) = p0 z / p0.z()): the image
// motion per metre of first-frame depth; p = T p0.
Eigen::Vector2d depth_image_motion(const Intrinsics& K, const Pose& T, const Eigen::Vector3d& p0,
                                   const Eigen::Vector3d& p) {
  const Eigen::Vector3d d = T.linear() * (p0 / p0.z());
  const double iz = 1.0 / p.z();
  return {K.fx * iz * (d.x() - p.x() * iz * d.z()), K.fy * iz * (d.y() - p.y() * iz * d.z())};
}

}  // namespace

double chi2_lower_quantile(double dof) {
  // Wilson-Hilferty: chi^2_k quantile ~ k (1 - 2/(9k) + z sqrt(2/(9k)))^3, z = -1.645 (5 %).
  const double a = 2.0 / (9.0 * dof);
  const double cube = 1.0 - a - 1.6448536269514722 * std::sqrt(a);
  return std::max(1e-3 * dof, dof * cube * cube * cube);
}

Eigen::Vector3d centroid_of(const std::vector<Eigen::Vector3d>& points) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& p : points) c += p;
  return points.empty() ? c : Eigen::Vector3d(c / static_cast<double>(points.size()));
}

PoseUncertainty pose_uncertainty(const Intrinsics& K, const Pose& T,
                                 const std::vector<Eigen::Vector3d>& points,
                                 const std::vector<Eigen::Vector2d>& pixels, double noise_floor_px,
                                 const std::vector<double>& depth_spread_m) {
  const size_t n = std::min(points.size(), pixels.size());
  // The refinement weighs every pixel alike, so its covariance is the sandwich
  // H^-1 (sum J^T C J) H^-1 = sigma^2 H^-1 + H^-1 M H^-1, H = sum J^T J,
  // M = sum s^2 (J^T j)(J^T j)^T.
  Eigen::Matrix<double, 6, 6> H = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 6> M = Eigen::Matrix<double, 6, 6>::Zero();
  double squared_residuals = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d p = T * points[i];
    if (!(p.z() > 1e-6) || !(points[i].z() > 1e-6)) return undetermined(noise_floor_px);
    squared_residuals += (K.project(p) - pixels[i]).squaredNorm();
    const Eigen::Matrix<double, 2, 6> J = reprojection_jacobian(K, p);
    H.noalias() += J.transpose() * J;
    const double s = i < depth_spread_m.size() ? depth_spread_m[i] : 0.0;
    if (!(s > 0.0)) continue;
    const Eigen::Matrix<double, 6, 1> g =
        J.transpose() * depth_image_motion(K, T, points[i], p) * s;
    M.noalias() += g * g.transpose();
  }
  const double dof = 2.0 * static_cast<double>(n) - 6.0;
  const double sigma = std::max(
      noise_floor_px, dof > 0.0 ? std::sqrt(squared_residuals / chi2_lower_quantile(dof)) : 0.0);
  if (n < 3) return undetermined(sigma);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> eigen(H);
  const auto& lambda = eigen.eigenvalues();  // ascending
  if (eigen.info() != Eigen::Success || !(lambda(0) > 1e-12 * std::max(1.0, lambda(5))))
    return undetermined(sigma);
  const Eigen::Matrix<double, 6, 6> V = eigen.eigenvectors();
  const Eigen::Matrix<double, 6, 6> H_inverse =
      V * lambda.cwiseInverse().asDiagonal() * V.transpose();
  const Eigen::Matrix<double, 6, 6> covariance =
      sigma * sigma * H_inverse + H_inverse * M * H_inverse;
  // The centroid moves by d c = omega x c + v = [-[c]x  I] xi.
  const Eigen::Vector3d c = T * centroid_of(points);
  Eigen::Matrix<double, 3, 6> A;
  A << 0.0, c.z(), -c.y(), 1.0, 0.0, 0.0,  //
      -c.z(), 0.0, c.x(), 0.0, 1.0, 0.0,   //
      c.y(), -c.x(), 0.0, 0.0, 0.0, 1.0;
  PoseUncertainty u;
  u.noise_px = sigma;
  u.determined = true;
  u.rotation_std_deg =
      std::sqrt(std::max(0.0, largest_eigenvalue(covariance.topLeftCorner<3, 3>()))) * kRadToDeg;
  u.translation_std_mm =
      std::sqrt(std::max(0.0, largest_eigenvalue(A * covariance * A.transpose()))) * 1000.0;
  return u;
}

double motion_distance(const Pose& a, const Pose& b, const Eigen::Vector3d& centroid,
                       double tolerance_deg, double tolerance_mm) {
  const double rotation = rotation_distance(a, b) * kRadToDeg / tolerance_deg;
  const double translation = (a * centroid - b * centroid).norm() * 1000.0 / tolerance_mm;
  return std::max(rotation, translation);
}

}  // namespace gv2r::core
