#pragma once
// Phase 5 over the hardware interface: approach, grasp, and the follow phase of a planned
// joint trajectory with bounded depth compensation, streamed through hw::Arm.
//
//   1. open the gripper; blocking joint move to the pre-grasp solution (q_pregrasp);
//   2. straight-line TCP descent pre-grasp -> grasp (IK per stream period, warm-started);
//   3. close with the configured force; not holding afterwards = failure grasp_failure;
//   4. follow the smoothed joint trajectory at the arm's stream period. Every
//      measure_period_s the camera is read and the held object's depth error e_d is measured
//      on the anchors moved by the nominal motion (held_object_depth.hpp); with compensation
//      on, the nominal TCP is shifted along the camera depth axis by the bounded law
//      (core/trajectory/depth_compensation.hpp) and re-solved by IK (warm start);
//   5. hold for settle_s; for placing tasks open the gripper and retreat along the approach.
//
// The executor sees only the interface (camera frames, calibrated extrinsics, joint states):
// nothing of a simulator. Frames: base (the arm's), camera = OpenCV optical frame.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "core/anchors/anchor_set.hpp"
#include "core/config/config.hpp"
#include "core/kinematics/ik_solver.hpp"
#include "core/kinematics/kinematic_chain.hpp"
#include "core/pipeline/plan.hpp"
#include "core/pipeline/trial_failure.hpp"
#include "core/trajectory/depth_compensation.hpp"
#include "hardware/backend.hpp"
#include "hardware/execution/anchor_relocalizer.hpp"
#include "hardware/execution/held_object_depth.hpp"

namespace gv2r::hw {

struct ExecutionOptions {
  double approach_speed_fraction = 0.3;  ///< blocking move to the pre-grasp, of the speed limits
  double descent_duration_s = 1.5;       ///< straight-line pre-grasp -> grasp
  double grip_force_n = 15.0;            ///< per finger
  double settle_s = 1.0;                 ///< hold after the last trajectory sample
  bool release_at_end = false;           ///< open and retreat after the hold (placing tasks)
  double retreat_duration_s = 1.0;       ///< retreat back to the pre-grasp distance
  bool depth_compensation = true;        ///< apply the correction (it is measured either way)
  core::DepthCompensationParams depth;
  double measure_period_s = 0.1;  ///< camera reads during the follow phase (also the video rate)
  HeldObjectDepthOptions measurement;
  AnchorRelocalizerOptions relocalizer;  ///< finds the anchors in the live images (measurement)
  core::IkOptions ik;
  /// Reads `execution`, `depth_compensation` and `ik`; release_at_end from
  /// execution.release_tasks containing `task`. Throws InputError on bad values.
  static ExecutionOptions from_config(const core::Config& config, const std::string& task);
  bool operator==(const ExecutionOptions&) const = default;
};

/// One camera measurement of the follow phase.
struct ExecutionSample {
  double t_s = 0.0;  ///< time since the follow phase started (trajectory time), seconds
  core::Pose T_base_tcp_nominal = core::Pose::Identity();
  core::Pose T_base_tcp_cmd = core::Pose::Identity();  ///< with the correction in force
  bool measured = false;                               ///< enough anchors gave a valid depth
  double depth_error_m = 0.0;  ///< e_d = measured - expected depth of the held object (if measured)
  double correction_m = 0.0;   ///< signed step along the camera depth axis now commanded
  int anchors_used = 0;
  /// Per held anchor: where the nominal motion puts it in the image (px), and where the
  /// relocalizer found it (empty without relocalization; nothing for an anchor not found).
  std::vector<Eigen::Vector2d> predicted_uv;
  std::vector<std::optional<Eigen::Vector2d>> found_uv;
};

/// One control sample: a joint target streamed to the arm (every stream period), or the joint
/// state after the blocking move to the pre-grasp (the first sample).
struct ControlSample {
  /// When the target is due (the end of its stream period), seconds since the end of the
  /// blocking move to the pre-grasp.
  double t_s = 0.0;
  /// "pregrasp" (joint state read after the blocking move), "descent", "close", "to_start",
  /// "follow", "settle", "retreat" (placing tasks: after the release).
  const char* phase = "";
  Eigen::VectorXd q;                               ///< the joint target sent, rad
  core::Pose T_base_tcp = core::Pose::Identity();  ///< FK of q
};

/// Receives what the executor does, for recording and evaluation (never feeds back).
class ExecutionObserver {
 public:
  virtual ~ExecutionObserver() = default;
  virtual void on_frame(const RgbdFrame& /*frame*/) {}
  virtual void on_sample(const ExecutionSample& /*sample*/) {}
};

struct ExecutionResult {
  bool completed = false;  ///< every phase ran
  /// none, grasp_failure (nothing held after closing, or the object was lost before the end
  /// of the follow phase), or error: a backend fault (an exception while the arm could be
  /// moving).
  core::TrialFailure failure = core::TrialFailure::none;
  /// For a backend fault: the exception's message, then what the stop achieved (ending in
  /// kEmergencyStopAdvice when the stop was not acknowledged).
  std::string failure_detail;
  std::optional<StopReport> stop;  ///< backend fault: the stop sent after the fault
  std::vector<ExecutionSample> samples;
  std::vector<ControlSample> control;  ///< every streamed target, in order
  /// The joint state read from the arm at every camera read (each measure period): q is
  /// measured, T_base_tcp its FK; t_s and phase as for `control`.
  std::vector<ControlSample> measured;
  double control_period_s = 0.0;  ///< the arm's stream period
  double follow_start_s = 0.0;    ///< control time (ControlSample::t_s) of trajectory time 0
  int measured_samples = 0;
  double depth_error_rms_m = 0.0;  ///< camera-measured e_d over the measured samples
  double max_correction_m = 0.0;   ///< largest |correction| commanded
  double follow_duration_s = 0.0;  ///< trajectory time of the follow phase
};

/// Executes a feasible plan (plan.feasible and a selected grasp; InputError otherwise).
/// `anchors` are the first-frame anchors of the verification (camera frame of O0) and
/// `first_rgb` the O0 image they were sampled in (the depth measurement finds them in the live
/// images by their appearance there; empty: read at their projections). Any exception once
/// the first motion command may have been sent stops the arm (Arm::stop_and_confirm) and is
/// reported as failure error (a backend fault), not thrown.
ExecutionResult execute_plan(Backend& backend, const core::KinematicChain& chain,
                             const core::Plan& plan, const core::AnchorSet& anchors,
                             const cv::Mat& first_rgb, const ExecutionOptions& options,
                             ExecutionObserver* observer);

}  // namespace gv2r::hw
