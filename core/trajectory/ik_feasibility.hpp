#pragma once
// Per-frame IK feasibility of a TCP trajectory (the paper's PyBullet check): each frame is
// solved by damped least squares warm-started from the previous frame's solution, and is
// feasible only when the FK back-check is within the position / orientation thresholds
// (IkOptions::backcheck_*, config ik.*) and every joint is within its limits.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/kinematics/ik_solver.hpp"
#include "core/kinematics/kinematic_chain.hpp"
#include "core/trajectory/tcp_induction.hpp"

namespace gv2r::core {

struct FrameFeasibility {
  int index = 0;  ///< position in the trajectory
  int t = 0;      ///< frame index of the motion sample
  bool feasible = false;
  bool converged = false;
  Eigen::VectorXd q;  ///< IK solution (best found; within limits)
  double position_error_m = 0.0;
  double rotation_error_rad = 0.0;
  /// Why an infeasible frame failed, one entry per cause, each starting with its code:
  /// "position_error: ...", "rotation_error: ...", "joint_limit: <joint> at its lower/upper limit".
  std::vector<std::string> causes;
};

struct IkFeasibilityReport {
  std::vector<FrameFeasibility> frames;
  bool all_feasible = false;
  int feasible_count = 0;
  /// Trajectory positions (FrameFeasibility::index) of the infeasible frames.
  std::vector<int> infeasible_indices() const;
};

/// Solves every frame in order; frame 0 starts from `q_start` (e.g. the grasp IK solution),
/// frame k from frame k-1's solution. `q_start` must have chain.dof() entries (assertion).
IkFeasibilityReport check_ik_feasibility(const KinematicChain& chain,
                                         const TcpTrajectory& trajectory,
                                         const Eigen::VectorXd& q_start, const IkOptions& options,
                                         IkWorkspace& workspace);

}  // namespace gv2r::core
