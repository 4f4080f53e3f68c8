#include "hardware/fake/kinematic_fake_gripper.hpp"

#include <algorithm>

namespace gv2r::hw::fake {

KinematicFakeGripper::KinematicFakeGripper(double stroke_m)
    : stroke_m_(stroke_m), width_m_(stroke_m) {}

void KinematicFakeGripper::open() {
  std::lock_guard lock(mutex_);
  width_m_ = stroke_m_;
  holding_ = false;
}

void KinematicFakeGripper::close(double force_n) {
  std::lock_guard lock(mutex_);
  last_force_n_ = force_n;
  ++close_count_;
  if (object_width_m_ && *object_width_m_ > 0.0 && *object_width_m_ < width_m_) {
    width_m_ = *object_width_m_;
    holding_ = true;
  } else {
    width_m_ = 0.0;
    holding_ = false;
  }
}

double KinematicFakeGripper::width_m() {
  std::lock_guard lock(mutex_);
  return width_m_;
}

bool KinematicFakeGripper::holding_object() {
  std::lock_guard lock(mutex_);
  return holding_;
}

void KinematicFakeGripper::set_object_width(std::optional<double> width_m) {
  std::lock_guard lock(mutex_);
  object_width_m_ = width_m;
}

double KinematicFakeGripper::last_force_n() const {
  std::lock_guard lock(mutex_);
  return last_force_n_;
}

int KinematicFakeGripper::close_count() const {
  std::lock_guard lock(mutex_);
  return close_count_;
}

}  // namespace gv2r::hw::fake
