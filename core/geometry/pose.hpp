#pragma once
// Rigid transforms and the conversions the on-disk formats need.
// Convention (docs/architecture.md): T_a_b maps coordinates in frame b to frame a,
// T_a_b * T_b_c == T_a_c.

#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

namespace gv2r::core {

using Pose = Eigen::Isometry3d;

/// 16 numbers, row-major, as every JSON file of the project stores a pose.
std::array<double, 16> pose_to_row_major(const Pose& T);
/// Inverse of pose_to_row_major. Throws InputError (naming `what`) unless the values form a
/// rigid transform: finite, last row [0 0 0 1], rotation orthonormal with det +1 (tol 1e-4).
Pose pose_from_row_major(const std::vector<double>& values, const std::string& what);

/// Rotation angle of R in radians, in [0, pi].
double rotation_angle(const Eigen::Matrix3d& R);
/// Angle of the relative rotation between two poses (radians) and their translation distance.
double rotation_distance(const Pose& a, const Pose& b);
double translation_distance(const Pose& a, const Pose& b);

/// Geodesic interpolation between two poses: translation linear, rotation slerp; s in [0,1].
Pose interpolate(const Pose& a, const Pose& b, double s);

/// Builds a pose from translation and a quaternion (w, x, y, z); the quaternion is normalised.
Pose make_pose(const Eigen::Vector3d& translation, const Eigen::Quaterniond& rotation);

/// Rotation about a unit axis by `angle_rad`, with translation.
Pose make_pose(const Eigen::Vector3d& translation, const Eigen::Vector3d& axis, double angle_rad);

}  // namespace gv2r::core
