#pragma once
// Least-squares rigid transform between two corresponding 3D point sets (Kabsch / Umeyama
// without scale): the T minimising sum_i w_i |T p_i - q_i|^2. Used by the reproduced baselines
// for per-frame object poses from lifted 3D points (experiments/baselines/).

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "core/geometry/pose.hpp"

namespace gv2r::core {

struct RigidFit {
  Pose T = Pose::Identity();  ///< maps `from` points onto `to` points: q ~ T p
  double rms_error_m = 0.0;   ///< weighted RMS residual |T p_i - q_i| over the points, metres
};

/// Kabsch/Umeyama fit (no scale, reflection excluded: det R = +1). `weights` may be empty
/// (all 1) or one non-negative weight per point. Returns nullopt when fewer than 3 points
/// carry weight or they are degenerate (collinear or coincident: the second singular value of
/// the weighted covariance below `min_spread_m2`, in m^2). Throws std::invalid_argument when
/// the sizes differ (a programming error).
std::optional<RigidFit> fit_rigid_transform(const std::vector<Eigen::Vector3d>& from,
                                            const std::vector<Eigen::Vector3d>& to,
                                            const std::vector<double>& weights = {},
                                            double min_spread_m2 = 1e-10);

}  // namespace gv2r::core
