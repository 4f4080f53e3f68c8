#pragma once
// Client-side safety limits of the real arm, enforced whatever the caller asks: joint limits
// (from the URDF, shrunk by a margin), a joint-speed cap, a per-period step cap for streamed
// targets (<= 10 degrees, the controller's own limit) and a workspace box for the TCP in the
// base frame (through a forward-kinematics function supplied by the caller, e.g.
// core/kinematics). Radians, metres, seconds; the box is in the base frame.

#include <Eigen/Core>
#include <functional>
#include <numbers>
#include <string>
#include <vector>

#include "core/geometry/pose.hpp"
#include "hardware/realman/urdf_joint_limits.hpp"

namespace gv2r::hw::realman {

/// T_base_tcp of a joint configuration (radians).
using ForwardKinematics = std::function<core::Pose(const Eigen::VectorXd& joint_rad)>;

/// Axis-aligned box in the base frame, metres.
struct WorkspaceBox {
  Eigen::Vector3d min_m = Eigen::Vector3d::Constant(-1.0);
  Eigen::Vector3d max_m = Eigen::Vector3d::Constant(1.0);
  bool contains(const Eigen::Vector3d& p_base) const;
};

struct SafetyLimits {
  JointLimits joints;                    ///< from read_joint_limits(URDF)
  double joint_limit_margin_rad = 0.02;  ///< the usable range is [lower + margin, upper - margin]
  double max_joint_speed_rad_s = 0.5;    ///< cap on every joint's speed
  double max_step_rad = std::numbers::pi / 18.0;  ///< cap per streaming period, <= 10 degrees
  WorkspaceBox workspace_base;                    ///< where the TCP may be
  ForwardKinematics fk_base_tcp;                  ///< empty: the workspace box cannot be checked
  double path_sample_step_rad = 0.02;             ///< joint-space sampling of point-to-point moves
};

/// Result of checking a whole plan: every problem found (empty = the plan may run).
struct PlanCheck {
  std::vector<std::string> problems;
  bool ok() const { return problems.empty(); }
  /// One line: the first problems and how many more.
  std::string summary(std::size_t max_listed = 5) const;
};

class SafetyGuard {
 public:
  /// The controller refuses more than 10 degrees per joint between streamed frames.
  static constexpr double kControllerStepLimitRad = std::numbers::pi / 18.0;

  /// Throws core::InputError naming the limit when the limits are inconsistent (sizes differ,
  /// margin negative or too wide, step cap not in (0, 10 deg], speed cap <= 0, box empty).
  explicit SafetyGuard(SafetyLimits limits);

  const SafetyLimits& limits() const { return limits_; }
  int dof() const { return limits_.joints.dof(); }
  bool checks_workspace() const { return static_cast<bool>(limits_.fk_base_tcp); }
  /// The largest per-joint change allowed in one period: min(step cap, speed cap * period).
  double step_cap_rad(double period_s) const;

  /// Problems of one configuration: size, finiteness, joint limits, TCP inside the box.
  std::vector<std::string> configuration_problems(const Eigen::VectorXd& joint_rad) const;
  /// Problems of one streamed step (from -> to within period_s): the per-period cap.
  std::vector<std::string> step_problems(const Eigen::VectorXd& from_rad,
                                         const Eigen::VectorXd& to_rad, double period_s) const;
  /// Problems along a point-to-point joint move, which the controller interpolates in joint
  /// space: the configuration is checked every path_sample_step_rad of the largest joint change.
  std::vector<std::string> joint_move_problems(const Eigen::VectorXd& from_rad,
                                               const Eigen::VectorXd& to_rad) const;
  /// Checks a whole joint trajectory before any motion: every point, every consecutive step
  /// streamed at period_s and, when `start_rad` is given, the point-to-point approach from
  /// the current configuration to plan[0].
  PlanCheck validate_plan(const std::vector<Eigen::VectorXd>& plan_rad, double period_s,
                          const Eigen::VectorXd* start_rad = nullptr) const;

 private:
  SafetyLimits limits_;
};

}  // namespace gv2r::hw::realman
