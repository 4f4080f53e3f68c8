#include "hardware/realman/joint_jump_check.hpp"

#include <algorithm>
#include <cstdio>

namespace gv2r::hw::realman {

JointJumpCheck::JointJumpCheck(Eigen::VectorXd velocity_rad_s, double factor, double slack_rad)
    : velocity_rad_s_(std::move(velocity_rad_s)), factor_(factor), slack_rad_(slack_rad) {}

std::string JointJumpCheck::check(const Eigen::VectorXd& joint_rad, Clock::time_point at,
                                  double min_interval_s, const std::vector<std::string>& names) {
  if (previous_ && previous_->joint_rad.size() == joint_rad.size() &&
      velocity_rad_s_.size() == joint_rad.size()) {
    const double dt_s =
        std::max(std::chrono::duration<double>(at - previous_->at).count(), min_interval_s);
    for (Eigen::Index i = 0; i < joint_rad.size(); ++i) {
      const double jump = std::abs(joint_rad[i] - previous_->joint_rad[i]);
      const double allowed = velocity_rad_s_[i] * dt_s * factor_ + slack_rad_;
      if (jump <= allowed) continue;
      const std::string name = static_cast<std::size_t>(i) < names.size()
                                   ? names[static_cast<std::size_t>(i)]
                                   : "joint " + std::to_string(i + 1);
      char text[200];
      std::snprintf(text, sizeof(text),
                    "%s moved %.4f rad in %.3f s since the previous report; its speed limit "
                    "%.3g rad/s allows at most %.4f rad",
                    name.c_str(), jump, dt_s, velocity_rad_s_[i], allowed);
      return text;
    }
  }
  previous_ = Report{joint_rad, at};
  return "";
}

}  // namespace gv2r::hw::realman
