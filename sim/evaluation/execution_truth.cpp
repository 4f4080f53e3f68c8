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
    : twin_(std::move(twin)), object_(std::move(object)) {
  p_camera_start_ =
      twin_->T_base_camera_true().inverse() * twin_->object_pose(object_).translation();
}

void ExecutionTruthRecorder::on_sample(const hw::ExecutionSample& sample) {
  if (!have_start_tcp_) {
    T_base_tcp_start_ = sample.T_base_tcp_nominal;
    have_start_tcp_ = true;
  }
  const core::Pose R = twin_->T_base_camera_reported();
  const core::Pose M_camera =
      R.inverse() * sample.T_base_tcp_nominal * T_base_tcp_start_.inverse() * R;
  const Eigen::Vector3d intended = M_camera * p_camera_start_;
  const Eigen::Vector3d actual =
      twin_->T_base_camera_true().inverse() * twin_->object_pose(object_).translation();
  errors_m_.push_back(actual - intended);
}

ExecutionError ExecutionTruthRecorder::result() const {
  ExecutionError error;
  error.samples = static_cast<int>(errors_m_.size());
  if (errors_m_.empty()) return error;
  double z2 = 0, p2 = 0;
  for (const Eigen::Vector3d& e : errors_m_) {
    z2 += e.z() * e.z();
    p2 += e.squaredNorm();
    error.depth_axis_max_mm = std::max(error.depth_axis_max_mm, 1000.0 * std::abs(e.z()));
  }
  error.depth_axis_rms_mm = 1000.0 * std::sqrt(z2 / errors_m_.size());
  error.position_rms_mm = 1000.0 * std::sqrt(p2 / errors_m_.size());
  error.depth_axis_final_mm = 1000.0 * errors_m_.back().z();
  return error;
}

}  // namespace gv2r::sim
