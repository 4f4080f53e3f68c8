#pragma once
// A kinematic fake arm for tests: no dynamics, no clock. move_to_joints jumps to the target,
// stream_joint_target jumps to the target and returns at once (no pacing). It records every
// command so tests can check what reached "the robot". Thread-safe (the RM emulator drives
// it from its server thread while a test reads it).

#include <mutex>
#include <string>
#include <vector>

#include "hardware/arm.hpp"

namespace gv2r::hw::fake {

class KinematicFakeArm : public Arm {
 public:
  struct Command {
    std::string kind;  ///< "move", "stream" or "stop"
    Eigen::VectorXd target_rad;
    double speed_fraction = 0.0;
  };

  explicit KinematicFakeArm(Eigen::VectorXd initial_rad, double stream_period_s = 0.02);

  int dof() const override;
  JointState joint_state() override;
  void move_to_joints(const Eigen::VectorXd& target_rad, double speed_fraction) override;
  double stream_period_s() const override { return stream_period_s_; }
  void stream_joint_target(const Eigen::VectorXd& target_rad) override;
  void stop() noexcept override;

  std::vector<Command> commands() const;
  Eigen::VectorXd position_rad() const;

 private:
  mutable std::mutex mutex_;
  Eigen::VectorXd position_rad_;
  double stream_period_s_;
  std::vector<Command> commands_;
};

}  // namespace gv2r::hw::fake
