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
  SmoothingOptions smoothing;
  /// Reads the `ik` and `trajectory` sections. Throws InputError.
  static TrajectoryOptions from_config(const Config& config);
};

struct TrajectoryPlan {
  IkFeasibilityReport ik;       ///< per frame (the waypoints)
  SmoothedTrajectory smoothed;  ///< timed, smoothed joint trajectory and its back-check
  bool feasible = false;        ///< every frame feasible and the smoothed back-check holds
};

/// Throws InputError on invalid options; q_start must have chain.dof() entries (assertion).
/// An empty trajectory is infeasible.
TrajectoryPlan plan_joint_trajectory(const KinematicChain& chain, const TcpTrajectory& trajectory,
                                     const Eigen::VectorXd& q_start,
                                     const TrajectoryOptions& options, IkWorkspace& workspace);

}  // namespace gv2r::core
