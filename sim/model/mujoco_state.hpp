#pragma once
// Reading poses, speeds and contacts out of mjData (the base frame is MuJoCo's world frame).

#include <mujoco/mujoco.h>

#include "core/geometry/pose.hpp"

namespace gv2r::sim {

/// T_base_body of body `body_id` (after mj_kinematics / mj_forward / mj_step).
core::Pose body_pose(const mjData* data, int body_id);
/// T_base_geom of geom `geom_id`.
core::Pose geom_pose(const mjData* data, int geom_id);
/// T_base_site of site `site_id`.
core::Pose site_pose(const mjData* data, int site_id);
/// Linear speed of the origin of a body with a free joint (m/s), from qvel.
double free_body_speed(const mjModel* model, const mjData* data, int body_id);
/// Whether any geom of body `body_id` is in contact with a geom of geom group `group`.
bool body_touches_group(const mjModel* model, const mjData* data, int body_id, int group);
/// Yaw (rotation about base z) of the body's x axis, radians in (-pi, pi].
double body_yaw(const mjData* data, int body_id);

}  // namespace gv2r::sim
