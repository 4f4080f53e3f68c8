#include "hardware/fake/kinematic_fake_arm.hpp"

#include <stdexcept>

namespace gv2r::hw::fake {

KinematicFakeArm::KinematicFakeArm(Eigen::VectorXd initial_rad, double stream_period_s)
    : position_rad_(std::move(initial_rad)), stream_period_s_(stream_period_s) {}

int KinematicFakeArm::dof() const {
  std::lock_guard lock(mutex_);
  return static_cast<int>(position_rad_.size());
}

JointState KinematicFakeArm::joint_state() {
  std::lock_guard lock(mutex_);
  JointState state;
  state.position_rad = position_rad_;
  return state;
}

void KinematicFakeArm::move_to_joints(const Eigen::VectorXd& target_rad, double speed_fraction) {
  std::lock_guard lock(mutex_);
  if (target_rad.size() != position_rad_.size())
    throw std::runtime_error("KinematicFakeArm: target has the wrong number of joints");
  commands_.push_back({"move", target_rad, speed_fraction});
  position_rad_ = target_rad;
}

void KinematicFakeArm::stream_joint_target(const Eigen::VectorXd& target_rad) {
  std::lock_guard lock(mutex_);
  if (target_rad.size() != position_rad_.size())
    throw std::runtime_error("KinematicFakeArm: target has the wrong number of joints");
  commands_.push_back({"stream", target_rad, 0.0});
  position_rad_ = target_rad;
}

void KinematicFakeArm::stop() noexcept {
  std::lock_guard lock(mutex_);
  try {
    commands_.push_back({"stop", position_rad_, 0.0});
  } catch (...) {
  }
}

std::vector<KinematicFakeArm::Command> KinematicFakeArm::commands() const {
  std::lock_guard lock(mutex_);
  return commands_;
}

Eigen::VectorXd KinematicFakeArm::position_rad() const {
  std::lock_guard lock(mutex_);
  return position_rad_;
}

}  // namespace gv2r::hw::fake
