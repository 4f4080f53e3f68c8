#include "sim/sensor/camera_model.hpp"

#include <cmath>
#include <stdexcept>

namespace gv2r::sim {

double fovy_deg_for(double fy_px, int height_px) {
  return 2.0 * std::atan(0.5 * height_px / fy_px) * 180.0 / M_PI;
}

core::Intrinsics mujoco_camera_intrinsics(double fovy_deg, int width, int height) {
  core::Intrinsics K;
  K.width = width;
  K.height = height;
  K.fy = 0.5 * height / std::tan(0.5 * fovy_deg * M_PI / 180.0);
  K.fx = K.fy;
  K.cx = 0.5 * (width - 1);
  K.cy = 0.5 * (height - 1);
  return K;
}

core::Pose look_at(const Eigen::Vector3d& position, const Eigen::Vector3d& target) {
  const Eigen::Vector3d forward = target - position;
  if (forward.norm() < 1e-9) throw std::invalid_argument("look_at: target equals position");
  const Eigen::Vector3d z = forward.normalized();
  const Eigen::Vector3d x_raw = z.cross(Eigen::Vector3d::UnitZ());
  if (x_raw.norm() < 1e-6) throw std::invalid_argument("look_at: vertical view direction");
  const Eigen::Vector3d x = x_raw.normalized();
  const Eigen::Vector3d y = z.cross(x);  // points down in the image
  core::Pose T = core::Pose::Identity();
  T.linear().col(0) = x;
  T.linear().col(1) = y;
  T.linear().col(2) = z;
  T.translation() = position;
  return T;
}

Eigen::Matrix3d R_mujoco_camera_opencv() { return Eigen::Vector3d(1, -1, -1).asDiagonal(); }

core::Pose camera_pose_from_mujoco(const mjData* data, int camera_id) {
  core::Pose T_base_mjcam = core::Pose::Identity();
  for (int r = 0; r < 3; ++r) {
    T_base_mjcam.translation()(r) = data->cam_xpos[3 * camera_id + r];
    for (int c = 0; c < 3; ++c)
      T_base_mjcam.linear()(r, c) = data->cam_xmat[9 * camera_id + 3 * r + c];
  }
  core::Pose T_mjcam_camera = core::Pose::Identity();
  T_mjcam_camera.linear() = R_mujoco_camera_opencv();
  return T_base_mjcam * T_mjcam_camera;
}

}  // namespace gv2r::sim
