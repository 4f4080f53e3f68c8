#pragma once
// Joint limits of the arm read from the URDF (assets/rm75/rm75.urdf is the single source of
// kinematic truth; no second copy of the limits lives in code).

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

namespace gv2r::hw::realman {

/// Position and velocity limits of the arm joints, in joint order. Radians, rad/s.
struct JointLimits {
  std::vector<std::string> names;
  Eigen::VectorXd lower_rad;
  Eigen::VectorXd upper_rad;
  Eigen::VectorXd velocity_rad_s;
  int dof() const { return static_cast<int>(names.size()); }
};

/// The RM75 arm joints in chain order ("joint_1" .. "joint_7").
std::vector<std::string> rm75_arm_joint_names();

/// Reads the <limit> of each named revolute/prismatic joint with urdfdom. Throws
/// core::InputError naming the file and joint when the file cannot be parsed, a joint is
/// missing, has no limits, or lower > upper / velocity <= 0.
JointLimits read_joint_limits(const std::filesystem::path& urdf_path,
                              const std::vector<std::string>& joint_names);

/// The project's RM75 URDF (GV2R_ASSETS_DIR/rm75/rm75.urdf).
std::filesystem::path default_rm75_urdf_path();

}  // namespace gv2r::hw::realman
