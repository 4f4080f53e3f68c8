#include "core/trajectory/ik_feasibility.hpp"

#include <cassert>
#include <cmath>
#include <sstream>

namespace gv2r::core {

std::vector<int> IkFeasibilityReport::infeasible_indices() const {
  std::vector<int> indices;
  for (const auto& frame : frames)
    if (!frame.feasible) indices.push_back(frame.index);
  return indices;
}

IkFeasibilityReport check_ik_feasibility(const KinematicChain& chain,
                                         const TcpTrajectory& trajectory,
                                         const Eigen::VectorXd& q_start, const IkOptions& options,
                                         IkWorkspace& workspace) {
  assert(q_start.size() == chain.dof());
  IkFeasibilityReport report;
  report.frames.reserve(trajectory.size());
  Eigen::VectorXd seed = q_start;
  const Eigen::VectorXd lower = chain.lower_limits(), upper = chain.upper_limits();
  for (size_t k = 0; k < trajectory.size(); ++k) {
    const IkResult result = solve_ik(chain, trajectory[k].T_base_tcp, seed, options, workspace);
    FrameFeasibility frame;
    frame.index = static_cast<int>(k);
    frame.t = trajectory[k].t;
    frame.q = result.q;
    frame.converged = result.converged;
    frame.position_error_m = result.position_error_m;
    frame.rotation_error_rad = result.rotation_error_rad;
    frame.feasible = result.feasible;
    if (!frame.feasible) {
      std::ostringstream cause;
      if (result.position_error_m > options.backcheck_position_m) {
        cause << "position_error: " << result.position_error_m << " m > "
              << options.backcheck_position_m << " m";
        frame.causes.push_back(cause.str());
      }
      if (result.rotation_error_rad > options.backcheck_rotation_rad) {
        cause.str("");
        cause << "rotation_error: " << result.rotation_error_rad << " rad > "
              << options.backcheck_rotation_rad << " rad";
        frame.causes.push_back(cause.str());
      }
      // Not attempted (non-finite or out of reach): the solver says why.
      if (!result.target_in_reach)
        frame.causes.push_back("unreachable: " + result.infeasible_reason);
      // A joint held at its limit is the usual reason the error could not be closed.
      for (int i = 0; i < chain.dof(); ++i) {
        const auto& name = chain.joints()[static_cast<size_t>(i)].name;
        if (std::abs(result.q[i] - lower[i]) < 1e-6)
          frame.causes.push_back("joint_limit: " + name + " at its lower limit");
        else if (std::abs(result.q[i] - upper[i]) < 1e-6)
          frame.causes.push_back("joint_limit: " + name + " at its upper limit");
      }
    } else {
      ++report.feasible_count;
    }
    seed = result.q;
    report.frames.push_back(std::move(frame));
  }
  report.all_feasible = report.feasible_count == static_cast<int>(trajectory.size());
  return report;
}

}  // namespace gv2r::core
