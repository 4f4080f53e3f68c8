#pragma once
// Backend-neutral joint-space arm interface. Radians, seconds.

#include <Eigen/Core>
#include <limits>
#include <string>

namespace gv2r::hw {

/// The advice given whenever a stop could not be confirmed.
inline constexpr const char* kEmergencyStopAdvice = "STOP THE ARM WITH THE EMERGENCY STOP";

/// What a stop request achieved.
struct StopReport {
  bool acknowledged = false;  ///< the arm (or its controller) confirmed that it stopped
  std::string description;    ///< one line; ends with kEmergencyStopAdvice when not acknowledged
};

struct JointState {
  double stamp_s = 0.0;
  Eigen::VectorXd position_rad;
  Eigen::VectorXd velocity_rad_s;  ///< may be empty when the backend does not report it
};

class Arm {
 public:
  virtual ~Arm() = default;
  virtual int dof() const = 0;
  virtual JointState joint_state() = 0;
  /// Blocking point-to-point joint move; `speed_fraction` in (0, 1] of the joint speed limit.
  /// Throws std::runtime_error when the backend fails (the arm is stopped first).
  virtual void move_to_joints(const Eigen::VectorXd& target_rad, double speed_fraction) = 0;
  /// Period of the streaming interface, seconds.
  virtual double stream_period_s() const = 0;
  /// Sends one streamed joint target and returns at the start of the next period, so a
  /// caller loop runs at stream_period_s(). Targets must be close to each other (the real
  /// controller refuses > 10 degrees per period).
  virtual void stream_joint_target(const Eigen::VectorXd& target_rad) = 0;
  /// The largest joint speed a sequence of streamed targets may ask for, rad/s (a real arm's
  /// client-side cap; streamers rate-limit their targets to it). Infinite by default.
  virtual double max_stream_speed_rad_s() const { return std::numeric_limits<double>::infinity(); }
  /// Stops all motion now. Never throws.
  virtual void stop() noexcept = 0;
  /// Stops all motion now and says whether the stop was confirmed. Never throws. By default
  /// stop() and confirmed: an in-process arm has stopped when stop() returns.
  virtual StopReport stop_and_confirm() noexcept {
    stop();
    return {true, "arm stopped"};
  }
};

}  // namespace gv2r::hw
