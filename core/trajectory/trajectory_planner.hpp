#pragma once
// The whole joint-space check of a TCP trajectory S_tcp (paper Eq. ik_validated_tcp_trajectory):
// per-frame IK feasibility warm-started from q_start, time parameterisation under the joint
// velocity limits, joint smoothing and the second FK back-check.

#include <Eigen/Core>

#include "core/config/config.hpp"
#include "core/kinematics/ik_solver.hpp"
#include "core/kinematics/kinematic_chain.hpp"
#include "core/trajectory/ik_feasibility.hpp"
#include "core/trajectory/joint_smoothing.hpp"
#include "core/trajectory/tcp_induction.hpp"

namespace gv2r::core {

struct TrajectoryOptions {
  IkOptions ik;
  double frame_period_s = 0.1;  ///< nominal time between motion frames before velocity limits
  /// A trajectory whose velocity-limited timing lasts longer is infeasible: its joints would
  /// have to travel far between motion frames (IK branch changes, a jittering motion).
  double max_duration_s = 60.0;
  SmoothingOptions smoothing;
  /// Reads the `ik` and `trajectory` sections. Throws InputError.
  static TrajectoryOptions from_config(const Config& config);
  /// Member-wise (the defaults test compares from_config(defaults) with X{}).
  bool operator==(const TrajectoryOptions&) const = default;
};

struct TrajectoryPlan {
  IkFeasibilityReport ik;       ///< per frame (the waypoints)
  SmoothedTrajectory smoothed;  ///< timed, smoothed joint trajectory and its back-check
  bool within_duration = true;  ///< the timed trajectory lasts at most max_duration_s
  bool feasible = false;        ///< every frame feasible, the back-check holds, within_duration
};

/// Throws InputError on invalid options; q_start must have chain.dof() entries (assertion).
/// An empty trajectory is infeasible.
TrajectoryPlan plan_joint_trajectory(const KinematicChain& chain, const TcpTrajectory& trajectory,
                                     const Eigen::VectorXd& q_start,
                                     const TrajectoryOptions& options, IkWorkspace& workspace);

}  // namespace gv2r::core
