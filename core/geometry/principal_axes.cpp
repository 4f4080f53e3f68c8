#include "core/geometry/principal_axes.hpp"

#include <Eigen/Eigenvalues>

namespace gv2r::core {

PrincipalAxes principal_axes(const std::vector<Eigen::Vector3d>& points) {
  PrincipalAxes result;
  if (points.empty()) return result;
  const double n = static_cast<double>(points.size());
  for (const auto& p : points) result.mean += p / n;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const auto& p : points) covariance += (p - result.mean) * (p - result.mean).transpose();
  covariance /= n;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(covariance);
  result.variances = eigen.eigenvalues();
  result.axes = eigen.eigenvectors();
  return result;
}

}  // namespace gv2r::core
