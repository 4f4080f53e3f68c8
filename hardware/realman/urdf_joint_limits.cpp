#include "hardware/realman/urdf_joint_limits.hpp"

#include <urdf_parser/urdf_parser.h>

#include "core/common/error.hpp"

namespace gv2r::hw::realman {

std::vector<std::string> rm75_arm_joint_names() {
  return {"joint_1", "joint_2", "joint_3", "joint_4", "joint_5", "joint_6", "joint_7"};
}

std::filesystem::path default_rm75_urdf_path() {
  return std::filesystem::path(GV2R_ASSETS_DIR) / "rm75" / "rm75.urdf";
}

JointLimits read_joint_limits(const std::filesystem::path& urdf_path,
                              const std::vector<std::string>& joint_names) {
  const std::string file = urdf_path.string();
  core::require_input(std::filesystem::exists(urdf_path), file + ": URDF file not found");
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDFFile(file);
  core::require_input(model != nullptr, file + ": not a valid URDF");
  core::require_input(!joint_names.empty(), file + ": no arm joints requested");
  JointLimits limits;
  const auto n = static_cast<Eigen::Index>(joint_names.size());
  limits.lower_rad.resize(n);
  limits.upper_rad.resize(n);
  limits.velocity_rad_s.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const std::string& name = joint_names[static_cast<std::size_t>(i)];
    const urdf::JointConstSharedPtr joint = model->getJoint(name);
    core::require_input(joint != nullptr, file + ": joint '" + name + "' not found");
    core::require_input(
        joint->type == urdf::Joint::REVOLUTE || joint->type == urdf::Joint::PRISMATIC,
        file + ": joint '" + name + "' is not a limited revolute or prismatic joint");
    core::require_input(joint->limits != nullptr, file + ": joint '" + name + "' has no <limit>");
    core::require_input(joint->limits->lower < joint->limits->upper,
                        file + ": joint '" + name + "' has lower >= upper");
    core::require_input(joint->limits->velocity > 0.0,
                        file + ": joint '" + name + "' has no positive velocity limit");
    limits.names.push_back(name);
    limits.lower_rad[i] = joint->limits->lower;
    limits.upper_rad[i] = joint->limits->upper;
    limits.velocity_rad_s[i] = joint->limits->velocity;
  }
  return limits;
}

}  // namespace gv2r::hw::realman
