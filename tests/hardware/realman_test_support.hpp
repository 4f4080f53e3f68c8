#pragma once
// Shared pieces of the RealMan tests: a kinematic fake robot behind a loopback emulator,
// fast session options (short timeouts keep the suite at a few seconds), a log capture and a
// linear stand-in for the forward kinematics (core/kinematics is plugged in by the app).

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "hardware/fake/kinematic_fake_arm.hpp"
#include "hardware/fake/kinematic_fake_gripper.hpp"
#include "hardware/realman/realman_arm.hpp"
#include "hardware/realman/realman_gripper.hpp"
#include "hardware/realman/rm_emulator.hpp"
#include "hardware/realman/rm_session.hpp"
#include "hardware/realman/safety_guard.hpp"
#include "hardware/realman/urdf_joint_limits.hpp"

namespace gv2r::hw::realman::testing {

/// Collects log lines (thread-safe).
class LogCapture {
 public:
  std::function<void(const std::string&)> sink() {
    return [this](const std::string& line) {
      std::lock_guard lock(mutex_);
      lines_.push_back(line);
    };
  }
  std::vector<std::string> lines() const {
    std::lock_guard lock(mutex_);
    return lines_;
  }
  bool contains(const std::string& text) const {
    for (const auto& line : lines())
      if (line.find(text) != std::string::npos) return true;
    return false;
  }

 private:
  mutable std::mutex mutex_;
  std::vector<std::string> lines_;
};

/// Not the RM75: TCP = (0.3 q1, 0.3 q2, 0.5 + 0.3 q3) so that the workspace box is easy to
/// reach in a test. Stands in for core/kinematics.
inline core::Pose linear_fake_fk(const Eigen::VectorXd& q) {
  core::Pose T = core::Pose::Identity();
  T.translation() = Eigen::Vector3d(0.3 * q[0], 0.3 * q[1], 0.5 + 0.3 * q[2]);
  return T;
}

inline SafetyLimits test_limits(bool with_fk = true) {
  SafetyLimits limits;
  limits.joints = read_joint_limits(default_rm75_urdf_path(), rm75_arm_joint_names());
  limits.joint_limit_margin_rad = 0.02;
  limits.max_joint_speed_rad_s = 0.5;
  limits.max_step_rad = SafetyGuard::kControllerStepLimitRad;
  limits.workspace_base.min_m = Eigen::Vector3d(-0.3, -0.3, 0.2);
  limits.workspace_base.max_m = Eigen::Vector3d(0.3, 0.3, 0.8);
  if (with_fk) limits.fk_base_tcp = linear_fake_fk;
  return limits;
}

inline Eigen::VectorXd home() { return Eigen::VectorXd::Zero(7); }

/// A kinematic fake RM75 behind the emulator, on a free loopback port.
struct EmulatedRobot {
  fake::KinematicFakeArm arm{home()};
  fake::KinematicFakeGripper gripper{0.08};
  RmEmulator emulator{arm, gripper};

  std::vector<std::string> names() const { return emulator.received_names(); }
  /// Motion commands received (in order).
  std::vector<std::string> motion_names() const {
    std::vector<std::string> motion;
    for (const auto& name : names())
      if (is_motion_command(name)) motion.push_back(name);
    return motion;
  }
};

inline SessionOptions fast_session(int port, bool execute, LogCapture* log = nullptr) {
  SessionOptions options;
  options.host = "127.0.0.1";
  options.port = port;
  options.connect_timeout_s = 1.0;
  options.reply_timeout_s = 0.3;
  options.stop_timeout_s = 0.3;
  options.execute = execute;
  options.log = log ? log->sink() : [](const std::string&) {};
  return options;
}

inline RealManArmOptions fast_arm_options() {
  RealManArmOptions options;
  options.stream_period_s = 0.005;  // faster than any controller: keeps the tests short
  options.motion_timeout_s = 0.5;
  return options;
}

/// A straight joint-space ramp of `steps` streamed targets from `from` with a per-step change
/// `step_rad` on joint `joint`.
inline std::vector<Eigen::VectorXd> ramp(const Eigen::VectorXd& from, int joint, double step_rad,
                                         int steps) {
  std::vector<Eigen::VectorXd> plan;
  Eigen::VectorXd q = from;
  for (int k = 0; k < steps; ++k) {
    q[joint] += step_rad;
    plan.push_back(q);
  }
  return plan;
}

}  // namespace gv2r::hw::realman::testing
