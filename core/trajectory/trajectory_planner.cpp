#include "core/trajectory/trajectory_planner.hpp"

#include "core/common/error.hpp"
#include "core/trajectory/time_parameterisation.hpp"

namespace gv2r::core {

TrajectoryOptions TrajectoryOptions::from_config(const Config& config) {
  TrajectoryOptions o;
  o.ik = IkOptions::from_config(config);
  o.frame_period_s = config.get<double>("trajectory.frame_period_s");
  o.max_duration_s = config.get<double>("trajectory.max_duration_s");
  o.smoothing.output_period_s = config.get<double>("trajectory.output_period_s");
  o.smoothing.window = config.get<int>("trajectory.smooth_window");
  o.smoothing.order = config.get<int>("trajectory.smooth_order");
  o.smoothing.velocity_scale = config.get<double>("trajectory.velocity_scale");
  o.smoothing.max_retime_iterations = config.get<int>("trajectory.max_retime_iterations");
  require_input(o.frame_period_s > 0.0, "config: trajectory.frame_period_s must be > 0");
  require_input(o.max_duration_s > 0.0, "config: trajectory.max_duration_s must be > 0");
  require_input(o.smoothing.output_period_s > 0.0,
                "config: trajectory.output_period_s must be > 0");
  require_input(o.smoothing.velocity_scale > 0.0 && o.smoothing.velocity_scale <= 1.0,
                "config: trajectory.velocity_scale must be in (0, 1]");
  require_input(o.smoothing.window >= 1 && o.smoothing.window % 2 == 1,
                "config: trajectory.smooth_window must be odd and >= 1");
  require_input(o.smoothing.order >= 0 && o.smoothing.order < o.smoothing.window,
                "config: trajectory.smooth_order must be in [0, smooth_window)");
  return o;
}

TrajectoryPlan plan_joint_trajectory(const KinematicChain& chain, const TcpTrajectory& trajectory,
                                     const Eigen::VectorXd& q_start,
                                     const TrajectoryOptions& options, IkWorkspace& workspace) {
  TrajectoryPlan plan;
  if (trajectory.empty()) return plan;
  plan.ik = check_ik_feasibility(chain, trajectory, q_start, options.ik, workspace);
  std::vector<Eigen::VectorXd> waypoints;
  waypoints.reserve(plan.ik.frames.size());
  for (const auto& frame : plan.ik.frames) waypoints.push_back(frame.q);
  const std::vector<double> times = time_parameterise(
      waypoints, chain.velocity_limits(), options.frame_period_s, options.smoothing.velocity_scale);
  plan.smoothed =
      smooth_joint_trajectory(chain, trajectory, waypoints, times, options.smoothing, options.ik);
  const auto& timed = plan.smoothed.trajectory.time_s;
  plan.within_duration = !timed.empty() && timed.back() <= options.max_duration_s;
  plan.feasible = plan.ik.all_feasible && plan.smoothed.feasible && plan.within_duration;
  return plan;
}

}  // namespace gv2r::core
