#include "sim/evaluation/motion_error.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "core/common/error.hpp"

namespace gv2r::sim {

nlohmann::json MotionError::to_json() const {
  return {{"frames", frames},
          {"rotation_deg", rotation_deg_mean},
          {"rotation_deg_max", rotation_deg_max},
          {"translation_mm", translation_mm_mean},
          {"translation_mm_max", translation_mm_max}};
}

MotionError motion_error(const std::vector<core::MotionSample>& recovered,
                         const core::Pose& T_base_camera_reported,
                         const nlohmann::json& ground_truth,
                         const Eigen::Vector3d& p_camera_reference) {
  const std::string what = "ground truth";
  if (!ground_truth.contains("motion") || !ground_truth["motion"].is_array())
    throw core::InputError(what + ": missing array 'motion'");
  std::map<int, core::Pose> truth;
  for (const auto& frame : ground_truth["motion"]) {
    if (!frame.contains("t") || !frame.contains("dT_camera"))
      throw core::InputError(what + ": motion entry without 't' or 'dT_camera'");
    truth[frame["t"].get<int>()] = core::pose_from_row_major(
        frame["dT_camera"].get<std::vector<double>>(), what + " dT_camera");
  }
  MotionError error;
  const core::Pose T_camera_base = T_base_camera_reported.inverse();
  double rotation_sum = 0, translation_sum = 0;
  for (const core::MotionSample& sample : recovered) {
    const auto it = truth.find(sample.t);
    if (it == truth.end()) continue;
    const core::Pose dT_camera = T_camera_base * sample.dT_base * T_base_camera_reported;
    const double rotation_deg =
        core::rotation_distance(dT_camera, it->second) * 180.0 / 3.14159265358979323846;
    const double translation_mm =
        1000.0 * (dT_camera * p_camera_reference - it->second * p_camera_reference).norm();
    ++error.frames;
    rotation_sum += rotation_deg;
    translation_sum += translation_mm;
    error.rotation_deg_max = std::max(error.rotation_deg_max, rotation_deg);
    error.translation_mm_max = std::max(error.translation_mm_max, translation_mm);
  }
  if (error.frames == 0)
    throw core::InputError(what + ": no frame shared with the recovered motion");
  error.rotation_deg_mean = rotation_sum / error.frames;
  error.translation_mm_mean = translation_sum / error.frames;
  return error;
}

}  // namespace gv2r::sim
