#include "sim/evaluation/execution_truth.hpp"

#include <algorithm>
#include <cmath>

namespace gv2r::sim {

nlohmann::json ExecutionError::to_json(bool compensated) const {
  return {{"depth_axis_mm", depth_axis_rms_mm},
          {"depth_axis_max_mm", depth_axis_max_mm},
          {"depth_axis_final_mm", depth_axis_final_mm},
          {"position_rms_mm", position_rms_mm},
          {"samples", samples},
          {"compensated", compensated},
          {"source", "twin ground truth (true camera frame)"}};
}

ExecutionTruthRecorder::ExecutionTruthRecorder(std::shared_ptr<const Twin> twin, std::string object)
    : twin_(std::move(twin)),
      object_(std::move(object)),
      T_base_object_start_(twin_->object_pose(object_)) {}

void ExecutionTruthRecorder::on_sample(const hw::ExecutionSample& sample) {
  if (!have_start_tcp_) {
    T_base_tcp_start_ = sample.T_base_tcp_nominal;
    have_start_tcp_ = true;
  }
  const core::Pose R = twin_->T_base_camera_reported();
  const core::Pose M_camera =
      R.inverse() * sample.T_base_tcp_nominal * T_base_tcp_start_.inverse() * R;
  samples_.push_back({M_camera, twin_->object_pose(object_)});
}

ExecutionError ExecutionTruthRecorder::result(
    const std::optional<Eigen::Vector3d>& p_camera_reference) const {
  const core::Pose T_base_camera = twin_->T_base_camera_true();
  const Eigen::Vector3d p_camera_start =
      p_camera_reference
          ? *p_camera_reference
          : Eigen::Vector3d(T_base_camera.inverse() * T_base_object_start_.translation());
  std::vector<Eigen::Vector3d> errors_m;
  for (const Sample& s : samples_) {
    const Eigen::Vector3d intended = s.M_camera * p_camera_start;
    const Eigen::Vector3d actual = T_base_camera.inverse() * s.T_base_object *
                                   T_base_object_start_.inverse() * T_base_camera * p_camera_start;
    errors_m.push_back(actual - intended);
  }
  ExecutionError error;
  error.samples = static_cast<int>(errors_m.size());
  if (errors_m.empty()) return error;
  double z2 = 0, p2 = 0;
  for (const Eigen::Vector3d& e : errors_m) {
    z2 += e.z() * e.z();
    p2 += e.squaredNorm();
    error.depth_axis_max_mm = std::max(error.depth_axis_max_mm, 1000.0 * std::abs(e.z()));
  }
  error.depth_axis_rms_mm = 1000.0 * std::sqrt(z2 / errors_m.size());
  error.position_rms_mm = 1000.0 * std::sqrt(p2 / errors_m.size());
  error.depth_axis_final_mm = 1000.0 * errors_m.back().z();
  return error;
}

}  // namespace gv2r::sim
