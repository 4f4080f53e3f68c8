#pragma once
// The twin's RealSense-like camera: MuJoCo renders a pinhole with square pixels and the
// principal point at the image centre, so the intrinsics are fx = fy = (H/2) / tan(fovy/2),
// cx = (W-1)/2, cy = (H-1)/2 (pixel centres at integer coordinates). The optical frame is
// OpenCV's (x right, y down, z forward) = MuJoCo's camera frame rotated 180 deg about x.

#include <mujoco/mujoco.h>
#include <Eigen/Core>

#include "core/geometry/camera.hpp"
#include "core/geometry/pose.hpp"

namespace gv2r::sim {

/// Vertical field of view (degrees) of a pinhole with focal length `fy_px` and `height_px` rows.
double fovy_deg_for(double fy_px, int height_px);

/// The intrinsics of a MuJoCo camera with vertical field of view `fovy_deg` at width x height.
core::Intrinsics mujoco_camera_intrinsics(double fovy_deg, int width, int height);

/// T_base_camera (OpenCV optical frame) of a camera at `position` looking at `target` with
/// the image's up direction as close as possible to base +z. Throws std::invalid_argument
/// when the view direction is vertical or degenerate.
core::Pose look_at(const Eigen::Vector3d& position, const Eigen::Vector3d& target);

/// Rotation from the OpenCV optical frame to MuJoCo's camera frame (x right, y up, z back):
/// R_mujoco_opencv = diag(1, -1, -1).
Eigen::Matrix3d R_mujoco_camera_opencv();

/// T_base_camera (OpenCV optical frame) of MuJoCo camera `camera_id` in `data`.
core::Pose camera_pose_from_mujoco(const mjData* data, int camera_id);

}  // namespace gv2r::sim
