#pragma once
// The principal axes of a set of 3-D points: their mean, and the eigen-decomposition of their
// covariance (variances ascending, the unit axes as columns in the same order). Column 0 is the
// normal of the points' best-fit plane, column 2 their direction of largest spread.

#include <Eigen/Core>
#include <vector>

namespace gv2r::core {

struct PrincipalAxes {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  Eigen::Vector3d variances = Eigen::Vector3d::Zero();  ///< ascending, m^2
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();   ///< unit columns, order of variances
};

/// The principal axes of `points` (all zero variances and the identity axes for none).
PrincipalAxes principal_axes(const std::vector<Eigen::Vector3d>& points);

}  // namespace gv2r::core
