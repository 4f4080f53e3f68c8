#pragma once
// The 2x6 Jacobian of a pinhole projection with respect to a left perturbation of the pose:
// T <- exp(xi) T with xi = (omega, v) in the camera frame, so a transformed point p = T p0 moves
// by dp = omega x p + v. Shared by the PnP refinement and the pose covariance.

#include <Eigen/Core>

#include "core/geometry/camera.hpp"

namespace gv2r::core {

/// d Pi(K, p) / d xi at the camera-frame point p (p.z() > 0 required by the caller).
inline Eigen::Matrix<double, 2, 6> reprojection_jacobian(const Intrinsics& K,
                                                         const Eigen::Vector3d& p) {
  const double iz = 1.0 / p.z();
  Eigen::Matrix<double, 2, 3> projection;
  projection << K.fx * iz, 0.0, -K.fx * p.x() * iz * iz,  //
      0.0, K.fy * iz, -K.fy * p.y() * iz * iz;
  Eigen::Matrix<double, 3, 6> motion;
  motion << 0.0, p.z(), -p.y(), 1.0, 0.0, 0.0,  //
      -p.z(), 0.0, p.x(), 0.0, 1.0, 0.0,        //
      p.y(), -p.x(), 0.0, 0.0, 0.0, 1.0;
  return projection * motion;
}

}  // namespace gv2r::core
