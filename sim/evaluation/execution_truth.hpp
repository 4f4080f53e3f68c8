#pragma once
// Evaluation only (never feeds back into the run): the execution error of the follow phase
// measured on the twin's TRUE state, along the true camera's depth axis -- the error the
// bounded depth compensation (Phase 5) is meant to reduce.
//
// What the pipeline intends: the held object moves as the selected video showed,
//   p_camera(t) = M_camera(t) p_camera(0),  M_camera(t) = R^-1 (T_tcp_nominal(t)
//   T_tcp_nominal(0)^-1) R,
// with R = the calibrated T_base_camera it used (the TCP trajectory was induced as
// T_tcp(t) = dT_base(t) T_tcp(0), so the nominal TCP motion is dT_base(t) itself). What happens:
// the same point of the object moved by the object's TRUE motion, seen by the true camera. The
// point is the anchors' centroid (the held surface the compensation measures) or, without
// anchors, the object's origin. The error at each camera sample is their difference; its z
// component (camera depth axis) is the number the paper reports.

#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "hardware/execution/executor.hpp"
#include "sim/twin/twin.hpp"

namespace gv2r::sim {

struct ExecutionError {
  int samples = 0;
  double depth_axis_rms_mm = 0.0;    ///< RMS over the follow-phase samples of e_z
  double depth_axis_max_mm = 0.0;    ///< largest |e_z|
  double depth_axis_final_mm = 0.0;  ///< e_z at the last sample (signed)
  double position_rms_mm = 0.0;      ///< RMS of the whole 3D error, for context
  nlohmann::json to_json(bool compensated) const;
};

class ExecutionTruthRecorder final : public hw::ExecutionObserver {
 public:
  /// Construct right before the trial starts (the object is where O0 shows it): records the
  /// object's true pose as the motion's origin. `object` is the manipulated object's name.
  ExecutionTruthRecorder(std::shared_ptr<const Twin> twin, std::string object);
  void on_sample(const hw::ExecutionSample& sample) override;
  /// Zero samples when the follow phase never ran. `p_camera_reference`: the point evaluated,
  /// camera frame of O0 (e.g. the anchors' centroid); nullopt = the object's origin.
  ExecutionError result(const std::optional<Eigen::Vector3d>& p_camera_reference = {}) const;

 private:
  std::shared_ptr<const Twin> twin_;
  std::string object_;
  core::Pose T_base_object_start_;  ///< true pose at O0
  bool have_start_tcp_ = false;
  core::Pose T_base_tcp_start_ = core::Pose::Identity();
  struct Sample {
    core::Pose M_camera;       ///< intended motion, camera frame
    core::Pose T_base_object;  ///< true pose now
  };
  std::vector<Sample> samples_;
};

}  // namespace gv2r::sim
