#include "experiments/baselines/object_trajectory.hpp"

#include <stdexcept>

#include "core/verify/motion_smoothing.hpp"

namespace gv2r::exp {
namespace {

core::Pose object_frame(const Eigen::Vector3d& origin_camera) {
  core::Pose T = core::Pose::Identity();
  T.translation() = origin_camera;
  return T;
}

}  // namespace

std::vector<core::Pose> smooth_object_trajectory(const std::vector<core::Pose>& dT_camera,
                                                 const Eigen::Vector3d& object_origin_camera,
                                                 int window, int order) {
  if (window <= 1 || dT_camera.size() < 2) return dT_camera;
  const core::Pose T_camera_object0 = object_frame(object_origin_camera);
  std::vector<core::Pose> trajectory;
  trajectory.reserve(dT_camera.size());
  for (const auto& dT : dT_camera) trajectory.push_back(dT * T_camera_object0);
  const auto smoothed = core::smooth_poses(trajectory, window, order);
  std::vector<core::Pose> out;
  out.reserve(smoothed.size());
  const core::Pose T_object0_camera = T_camera_object0.inverse();
  for (const auto& T : smoothed) out.push_back(T * T_object0_camera);
  return out;
}

std::vector<core::Pose> interpolate_object_trajectory(const std::vector<int>& key_frames,
                                                      const std::vector<core::Pose>& key_dT_camera,
                                                      const Eigen::Vector3d& object_origin_camera,
                                                      int frame_count) {
  if (key_frames.empty() || key_frames.size() != key_dT_camera.size() || key_frames.front() != 0)
    throw std::invalid_argument("interpolate_object_trajectory: key frames must start at 0");
  for (size_t i = 1; i < key_frames.size(); ++i)
    if (key_frames[i] <= key_frames[i - 1])
      throw std::invalid_argument("interpolate_object_trajectory: key frames must increase");
  const core::Pose T_camera_object0 = object_frame(object_origin_camera);
  const core::Pose T_object0_camera = T_camera_object0.inverse();
  std::vector<core::Pose> out;
  out.reserve(static_cast<size_t>(frame_count));
  size_t segment = 0;  // key_frames[segment] <= t < key_frames[segment + 1]
  for (int t = 0; t < frame_count; ++t) {
    while (segment + 1 < key_frames.size() && key_frames[segment + 1] <= t) ++segment;
    if (segment + 1 == key_frames.size()) {
      out.push_back(key_dT_camera[segment]);
      continue;
    }
    const int a = key_frames[segment], b = key_frames[segment + 1];
    const core::Pose object_a = key_dT_camera[segment] * T_camera_object0;
    const core::Pose object_b = key_dT_camera[segment + 1] * T_camera_object0;
    const double s = static_cast<double>(t - a) / (b - a);
    out.push_back(core::interpolate(object_a, object_b, s) * T_object0_camera);
  }
  return out;
}

std::vector<core::MotionSample> base_frame_motion(const std::vector<core::Pose>& dT_camera,
                                                  const std::vector<bool>& measured,
                                                  const core::Pose& T_base_camera) {
  if (measured.size() != dT_camera.size())
    throw std::invalid_argument("base_frame_motion: sizes differ");
  const core::Pose T_camera_base = T_base_camera.inverse();
  std::vector<core::MotionSample> motion;
  motion.reserve(dT_camera.size());
  for (size_t t = 0; t < dT_camera.size(); ++t)
    motion.push_back({static_cast<int>(t), T_base_camera * dT_camera[t] * T_camera_base,
                      static_cast<bool>(measured[t])});
  return motion;
}

std::vector<core::MotionSample> smoothed_base_motion(const std::vector<core::FrameEstimate>& frames,
                                                     const Eigen::Vector3d& object_origin_camera,
                                                     int window, int order,
                                                     const core::Pose& T_base_camera) {
  const auto filled = core::fill_invalid_frames(frames);
  std::vector<core::Pose> poses;
  std::vector<bool> measured;
  for (const auto& [pose, valid] : filled) {
    poses.push_back(pose);
    measured.push_back(valid);
  }
  return base_frame_motion(smooth_object_trajectory(poses, object_origin_camera, window, order),
                           measured, T_base_camera);
}

}  // namespace gv2r::exp
