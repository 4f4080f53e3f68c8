#pragma once
// The hardware interface (hardware/camera.hpp, arm.hpp, gripper.hpp) implemented on the twin,
// and the "sim" backend factory. The pipeline sees only these interfaces; the twin behind
// them (for the task check) is reachable through twin_of().

#include <cstdint>
#include <memory>
#include <string>

#include "hardware/backend.hpp"
#include "sim/twin/twin.hpp"

namespace gv2r::sim {

/// RGB-D camera of the twin: captures advance nothing (rendering is instantaneous in
/// simulated time); depth carries the configured sensor noise; T_base_camera() is the
/// calibrated (residual-perturbed) pose.
class SimCamera : public hw::RgbdCamera {
 public:
  explicit SimCamera(std::shared_ptr<Twin> twin) : twin_(std::move(twin)) {}
  hw::RgbdFrame capture() override { return twin_->capture(); }
  core::Intrinsics intrinsics() const override { return twin_->intrinsics(); }
  core::Pose T_base_camera() const override { return twin_->T_base_camera_reported(); }
  const std::shared_ptr<Twin>& twin() const { return twin_; }

 private:
  std::shared_ptr<Twin> twin_;
};

/// The RM75 of the twin: blocking moves and streaming advance simulated time.
class SimArm : public hw::Arm {
 public:
  explicit SimArm(std::shared_ptr<Twin> twin) : twin_(std::move(twin)) {}
  int dof() const override { return static_cast<int>(twin_->robot().arm_joints.size()); }
  hw::JointState joint_state() override {
    return {twin_->time_s(), twin_->arm_position(), twin_->arm_velocity()};
  }
  void move_to_joints(const Eigen::VectorXd& target_rad, double speed_fraction) override {
    twin_->move_arm_to(target_rad, speed_fraction);
  }
  double stream_period_s() const override { return twin_->options().arm.stream_period_s; }
  void stream_joint_target(const Eigen::VectorXd& target_rad) override {
    twin_->stream_arm_target(target_rad);
  }
  /// The twin's per-period step limit (like the real controller's) as a speed, so that
  /// streamers rate-limit to it instead of tripping it.
  double max_stream_speed_rad_s() const override {
    return twin_->options().arm.max_stream_step_rad / twin_->options().arm.stream_period_s;
  }
  void stop() noexcept override { twin_->stop_arm(); }

 private:
  std::shared_ptr<Twin> twin_;
};

/// The parallel gripper of the twin (friction grasps only).
class SimGripper : public hw::Gripper {
 public:
  explicit SimGripper(std::shared_ptr<Twin> twin) : twin_(std::move(twin)) {}
  void open() override { twin_->open_gripper(); }
  void close(double force_n) override { twin_->close_gripper(force_n); }
  double width_m() override { return twin_->gripper_width_m(); }
  bool holding_object() override { return twin_->gripper_holding(); }

 private:
  std::shared_ptr<Twin> twin_;
};

/// Camera, arm and gripper sharing one twin.
hw::Backend make_sim_backend(std::shared_ptr<Twin> twin);

/// The twin behind a backend made by make_sim_backend (nullptr for other backends).
std::shared_ptr<Twin> twin_of(const hw::Backend& backend);

/// A scene seed given as text: a non-negative integer below 10^19. Throws core::InputError
/// ("--seed <text>: expected a non-negative integer").
std::uint64_t parse_seed(const std::string& text);

/// Registers "sim" with hw::register_backend. Options: "task" (required), "seed" (unsigned,
/// default 0), "perturb" (fixed | mild | moderate, default fixed); the twin is configured
/// from options.config. The factory throws core::InputError for bad options.
void register_backend();

}  // namespace gv2r::sim
