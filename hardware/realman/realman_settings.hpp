#pragma once
// The `realman` section of the configuration (assets/config/default.yaml), validated and
// turned into the options of the session, arm, gripper and safety guard.

#include <filesystem>

#include "core/config/config.hpp"
#include "hardware/realman/realman_arm.hpp"
#include "hardware/realman/realman_gripper.hpp"
#include "hardware/realman/rm_session.hpp"
#include "hardware/realman/safety_guard.hpp"

namespace gv2r::hw::realman {

struct RealmanSettings {
  SessionOptions session;  ///< execute is false here: only the caller's explicit flag sets it
  RealManArmOptions arm;
  RealManGripperOptions gripper;
  double max_joint_speed_rad_s = 0.5;
  double max_step_rad = 0.1745;
  double joint_limit_margin_rad = 0.02;
  WorkspaceBox workspace_base;
  std::filesystem::path urdf_path;  ///< resolved (default: the project's RM75 URDF)
};

/// Reads realman.* from `config`. Throws core::InputError naming the key when a value is out
/// of range (timeouts <= 0, period < 0.002 s, step cap > 10 deg, empty workspace box...).
RealmanSettings realman_settings(const core::Config& config);

/// Safety limits from the settings: joint limits read from the URDF, `fk_base_tcp` for the
/// workspace box (may be empty: the box is then not checked).
SafetyLimits safety_limits(const RealmanSettings& settings, ForwardKinematics fk_base_tcp);

}  // namespace gv2r::hw::realman
