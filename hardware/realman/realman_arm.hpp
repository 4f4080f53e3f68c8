#pragma once
#include <algorithm>
// hw::Arm for a RealMan RM75 over the JSON/TCP protocol. Every motion is checked by the
// SafetyGuard before anything is sent (refusals throw SafetyViolation), every exchange goes
// through the RmSession (dry run, reply matching, fault latch, stop on failure).
//
//   move_to_joints      -> movej, blocking until {"state":"current_trajectory_state",
//                          "device":0,...} (after the {"command":"movej",...} ack)
//   stream_joint_target -> movej_canfd at stream_period_s(), paced by this client; on Gen 2
//                          controllers each frame's {"state":"joint_state"} reply is awaited
//                          and its joints checked (count, finite, within the limits)
//   joint_state         -> get_current_arm_state
//   stop                -> set_arm_stop

#include <chrono>
#include <memory>
#include <numbers>
#include <optional>
#include <vector>

#include "hardware/arm.hpp"
#include "hardware/realman/joint_jump_check.hpp"
#include "hardware/realman/rm_session.hpp"
#include "hardware/realman/safety_guard.hpp"

namespace gv2r::hw::realman {

struct RealManArmOptions {
  double stream_period_s = 0.02;  ///< movej_canfd period; 0.02 s is the Gen 2 Ethernet minimum
  bool stream_replies = true;     ///< Gen 2 answers movej_canfd with joint_state; Gen 3 does not
  bool stream_follow = false;     ///< movej_canfd "follow" field
  /// A streaming pause longer than this starts a new stream from the measured joints; shorter
  /// pauses (a camera read between two targets) keep the last target as the step reference,
  /// as the controller's own limit is between consecutive frames (realman-json.md).
  double stream_resync_s = 0.5;
  int blend_radius_percent = 0;    ///< movej "r"
  double motion_timeout_s = 30.0;  ///< longest wait for a movej's trajectory-state message
  /// Joint speed at movej v = 100 %, rad/s (the controller's 180 deg/s).
  double controller_max_speed_rad_s = std::numbers::pi;
};

class RealManArm : public Arm {
 public:
  RealManArm(std::shared_ptr<RmSession> session, SafetyGuard guard, RealManArmOptions options = {});

  int dof() const override { return guard_.dof(); }
  /// get_current_arm_state (allowed in dry run). Throws RealmanFault on failure. In a dry run
  /// after a motion command: the joints that command would have left the arm at.
  JointState joint_state() override;
  /// The controller's full state report (joints, pose, errors).
  ArmState arm_state();

  /// movej to `target_rad`. speed_fraction in (0, 1] of the URDF joint speed limit, capped by
  /// max_joint_speed_rad_s. Refuses (SafetyViolation, nothing sent) a target outside the
  /// limits or a joint-space path leaving the workspace box. Throws RealmanFault on a link or
  /// controller failure (the arm is stopped first).
  void move_to_joints(const Eigen::VectorXd& target_rad, double speed_fraction) override;
  double stream_period_s() const override { return options_.stream_period_s; }
  /// movej_canfd to `target_rad`, then waits for the start of the next period. The step from
  /// the previous target (or from the measured joints when a stream starts) must be within
  /// SafetyGuard::step_cap_rad(period): otherwise SafetyViolation, the arm is stopped and
  /// nothing is sent.
  void stream_joint_target(const Eigen::VectorXd& target_rad) override;
  /// The guard's speed cap (or its per-period step cap, whichever is tighter).
  double max_stream_speed_rad_s() const override {
    return std::min(guard_.limits().max_joint_speed_rad_s,
                    guard_.limits().max_step_rad / options_.stream_period_s);
  }
  /// set_arm_stop. Never throws.
  void stop() noexcept override;
  /// set_arm_stop; acknowledged only when the controller answered it. Never throws.
  StopReport stop_and_confirm() noexcept override;

  /// Checks a joint trajectory (streamed at stream_period_s()) before any motion; with
  /// `from_current`, also the approach from the measured joints to plan_rad[0].
  PlanCheck validate_plan(const std::vector<Eigen::VectorXd>& plan_rad, bool from_current = true);
  /// Validates the whole plan first (SafetyViolation listing the problems, nothing sent),
  /// then movej to plan_rad[0] and streams the rest.
  void execute_plan(const std::vector<Eigen::VectorXd>& plan_rad, double approach_speed_fraction);

  /// The movej "v" field for a speed fraction: percent of controller_max_speed_rad_s, after
  /// the speed cap, at least 1.
  int movej_speed_percent(double speed_fraction) const;
  const SafetyGuard& guard() const { return guard_; }
  const std::shared_ptr<RmSession>& session() const { return session_; }

 private:
  using Clock = std::chrono::steady_clock;
  Eigen::VectorXd reference_position();
  [[noreturn]] void refuse(const std::string& command, const std::vector<std::string>& problems);
  /// Joints the controller reported: the arm's count, finite, within the URDF limits widened
  /// by a small slack, and no farther from the previous report than the URDF joint speeds
  /// allow in the time between them (JointJumpCheck). Anything else is a fault (the arm is
  /// stopped, RealmanFault).
  void check_reported_joints(const std::string& command, const Eigen::VectorXd& joint_rad);

  std::shared_ptr<RmSession> session_;
  SafetyGuard guard_;
  RealManArmOptions options_;
  JointJumpCheck jump_check_;
  std::optional<Eigen::VectorXd> last_target_rad_;  ///< last commanded (or dry-run) target
  bool streaming_ = false;
  Clock::time_point next_period_start_;
  Clock::time_point last_stream_send_;
};

}  // namespace gv2r::hw::realman
