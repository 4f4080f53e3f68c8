#pragma once
// The MuJoCo digital twin of one trial: RM75 + gripper (from the URDF), table, fixed RGB-D
// camera and the scene of one task, built from (task, layout level, seed). It owns the model,
// the data and (lazily) one renderer; it runs the joint position controllers and the gripper
// at every physics step and feeds the task's success monitor.
//
// Frames: base = MuJoCo world (RM75 base at the origin, table top at z = 0, z up). Camera
// poses are OpenCV optical frames. Units: metres, radians, seconds, newtons.
// Time: time_s() is simulated time; 0 is the first observation (after the initial settle).
// Ground truth (object poses, the true camera pose, the task check) is for evaluation and
// for the video stand-in; the pipeline only sees the hardware interface (sim_backend.hpp).

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "core/geometry/camera.hpp"
#include "core/geometry/pose.hpp"
#include "core/io/scene_bundle.hpp"
#include "hardware/camera.hpp"
#include "sim/model/mujoco_handles.hpp"
#include "sim/model/robot_mjcf.hpp"
#include "sim/render/renderer.hpp"
#include "sim/tasks/task.hpp"
#include "sim/twin/twin_options.hpp"

namespace gv2r::sim {

/// Physics + controller state, to render hypotheticals and come back (see save_state()).
struct TwinState {
  double time = 0;
  std::vector<double> qpos, qvel, act, warmstart;
  Eigen::VectorXd arm_reference, arm_reference_velocity, last_stream_target;
  double gripper_target_width = 0, gripper_goal_width = 0, gripper_force = 0;
};

class Twin {
 public:
  /// Builds and settles the scene. Throws core::InputError for a bad task/option and
  /// std::runtime_error when the model cannot be built.
  explicit Twin(const TwinOptions& options);
  ~Twin();
  Twin(const Twin&) = delete;
  Twin& operator=(const Twin&) = delete;

  const TwinOptions& options() const { return options_; }
  const RobotDescription& robot() const { return robot_; }
  const Task& task() const { return *task_; }
  const mjModel* model() const { return model_.get(); }
  const mjData* data() const { return data_.get(); }
  /// Mutable access for tools that need it (e.g. a numeric IK on a copy); stepping through
  /// it bypasses the controllers.
  mjData* mutable_data() { return data_.get(); }

  // ---- time ----
  double time_s() const;
  double timestep_s() const;
  /// One physics step with the controllers and the task monitor.
  void step();
  /// Steps for `duration_s` (rounded to whole steps).
  void advance(double duration_s);

  // ---- arm (7 joints, radians) ----
  Eigen::VectorXd arm_position() const;
  Eigen::VectorXd arm_velocity() const;
  /// Sets the position controllers' reference and its velocity feed-forward directly.
  void set_arm_reference(const Eigen::VectorXd& q_rad, const Eigen::VectorXd& qd_rad_s);
  /// Streams one target: the reference moves linearly to `q_rad` over one stream period while
  /// the physics runs; returns at the end of the period. Throws std::runtime_error when a
  /// value is not finite, outside the joint limits, or more than max_stream_step_rad away from
  /// the previous target.
  void stream_arm_target(const Eigen::VectorXd& q_rad);
  /// Blocking point-to-point move (quintic profile) with the joints' peak speed at
  /// `speed_fraction` of their limits, then waits to converge. Throws std::runtime_error on a
  /// bad target or when the arm ends farther than move_tolerance_rad from it.
  void move_arm_to(const Eigen::VectorXd& q_rad, double speed_fraction);
  /// Holds the current position (reference = measured, zero velocity).
  void stop_arm();
  /// Teleports the arm (positions, zero velocity, reference) without simulating.
  void reset_arm(const Eigen::VectorXd& q_rad);
  /// T_base_tcp from the simulated state (the URDF's tcp link).
  core::Pose T_base_tcp() const;

  // ---- gripper ----
  /// Non-blocking: the fingers move towards `width_m` at their speed limit, pushing with at
  /// most `force_n` per finger.
  void command_gripper(double width_m, double force_n);
  /// Blocking open / close (until the fingers stop or the timeout).
  void open_gripper();
  void close_gripper(double force_n);
  double gripper_width_m() const;
  /// Closed on something: the close command is active, the fingers are still and the width
  /// is above closed_width_m.
  bool gripper_holding() const;

  // ---- objects (free bodies) ----
  std::vector<std::string> object_names() const;
  /// T_base_object of a task object's body frame. Throws core::InputError for unknown names.
  core::Pose object_pose(const std::string& object) const;
  /// Kinematically places an object (zero velocity) and updates positions; for rendering
  /// hypothetical motions. Throws core::InputError for unknown names.
  void set_object_pose(const std::string& object, const core::Pose& T_base_object);

  /// Changes an object's mass (its inertia scales with it), e.g. to test payloads. Throws
  /// core::InputError for unknown names or a mass that is not positive.
  void set_object_mass(const std::string& object, double mass_kg);

  // ---- camera ----
  core::Intrinsics intrinsics() const;
  core::Pose T_base_camera_true() const;
  /// What a calibration would report: the truth with the configured residual.
  core::Pose T_base_camera_reported() const;
  /// Ground-truth render of the current state (no sensor noise). Reuses one OSMesa context.
  RenderedFrame render(const RenderOptions& options = {});
  /// The third-person witness camera (kWitnessCameraName) of the current state, colour only,
  /// at the image size: for looking at a trial, never given to the pipeline.
  cv::Mat render_witness();
  /// What the RealSense-like sensor delivers now: render + depth degradation (seeded).
  hw::RgbdFrame capture();
  /// Part masks (CV_8U 0/255) of `object` in a rendered frame, in part order.
  std::vector<core::PartMask> part_masks(const RenderedFrame& frame,
                                         const std::string& object) const;
  /// The current observation as a scene bundle: captured rgb + degraded depth, intrinsics,
  /// reported T_base_camera, masks of the manipulated object's visible parts (a part with no
  /// pixel or no valid depth is left out), task name, instruction.
  core::SceneBundle observation();

  // ---- task ----
  TaskOutcome task_outcome();
  /// Forgets the success monitor's history (time 0 of the episode).
  void reset_task_monitor();

  // ---- state ----
  TwinState save_state() const;
  /// Restores physics and controller state (not the task monitor's history).
  void restore_state(const TwinState& state);

 private:
  int object_body(const std::string& object) const;
  void check_arm_target(const Eigen::VectorXd& q_rad, const std::string& what) const;
  void apply_controls();

  TwinOptions options_;
  RobotDescription robot_;
  std::unique_ptr<Task> task_;
  ModelPtr model_;
  DataPtr data_;
  std::unique_ptr<Renderer> renderer_;
  std::unique_ptr<Renderer> witness_renderer_;
  DataPtr witness_data_;  // the state the witness renders (a copy)

  std::vector<int> arm_qpos_, arm_dof_, arm_actuator_;
  std::vector<int> finger_qpos_, finger_dof_, finger_actuator_;
  int tcp_site_ = -1;
  int camera_ = -1;

  Eigen::VectorXd arm_reference_, arm_reference_velocity_, last_stream_target_;
  double gripper_target_width_ = 0, gripper_goal_width_ = 0, gripper_force_ = 0;
  core::Pose T_base_camera_reported_;
  core::Random sensor_random_;
};

}  // namespace gv2r::sim
