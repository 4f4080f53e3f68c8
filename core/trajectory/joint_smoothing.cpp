#include "core/trajectory/joint_smoothing.hpp"

#include <algorithm>
#include <cmath>

#include "core/common/error.hpp"
#include "core/geometry/savitzky_golay.hpp"
#include "core/trajectory/cubic_spline.hpp"

namespace gv2r::core {
namespace {

// Nominal TCP pose at time t: between the two neighbouring frames.
Pose nominal_at(const TcpTrajectory& nominal, const std::vector<double>& times, double t) {
  if (t <= times.front()) return nominal.front().T_base_tcp;
  if (t >= times.back()) return nominal.back().T_base_tcp;
  const size_t k =
      static_cast<size_t>(std::upper_bound(times.begin(), times.end(), t) - times.begin()) - 1;
  const double s = (t - times[k]) / (times[k + 1] - times[k]);
  return interpolate(nominal[k].T_base_tcp, nominal[k + 1].T_base_tcp, s);
}

}  // namespace

SmoothedTrajectory smooth_joint_trajectory(const KinematicChain& chain,
                                           const TcpTrajectory& nominal,
                                           const std::vector<Eigen::VectorXd>& waypoints,
                                           const std::vector<double>& waypoint_time_s,
                                           const SmoothingOptions& options,
                                           const IkOptions& backcheck) {
  require_input(!waypoints.empty() && waypoints.size() == nominal.size() &&
                    waypoints.size() == waypoint_time_s.size(),
                "joint smoothing: waypoints, their times and the nominal trajectory must have "
                "the same non-zero length");
  require_input(options.output_period_s > 0.0, "config: trajectory.output_period_s must be > 0");
  require_input(options.velocity_scale > 0.0 && options.velocity_scale <= 1.0,
                "config: trajectory.velocity_scale must be in (0, 1]");
  require_input(options.window >= 1 && options.window % 2 == 1 && options.order >= 0 &&
                    options.order < options.window,
                "config: trajectory.smooth_window must be odd and >= 1, trajectory.smooth_order "
                "in [0, smooth_window)");
  const Eigen::ArrayXd velocity_limits = chain.velocity_limits().array();

  SmoothedTrajectory out;
  std::vector<double> times = waypoint_time_s;
  for (int attempt = 0;; ++attempt) {
    JointTrajectory trajectory;
    if (waypoints.size() == 1) {
      trajectory.time_s = {0.0};
      trajectory.q = {chain.clamp_to_limits(waypoints.front())};
    } else {
      const CubicSpline spline(times, waypoints, CubicSpline::Boundary::kAtRest);
      const double duration = times.back() - times.front();
      const int steps =
          std::max(1, static_cast<int>(std::ceil(duration / options.output_period_s - 1e-9)));
      for (int i = 0; i <= steps; ++i) {
        const double t = std::min(duration, i * options.output_period_s);
        trajectory.time_s.push_back(t);
        trajectory.q.push_back(spline.value(times.front() + t));
      }
      trajectory.q = savitzky_golay(trajectory.q, options.window, options.order);
      for (auto& q : trajectory.q) q = chain.clamp_to_limits(q);
    }
    double ratio = 0.0;
    for (size_t i = 1; i < trajectory.q.size(); ++i) {
      const double dt = trajectory.time_s[i] - trajectory.time_s[i - 1];
      if (dt <= 0.0) continue;
      ratio = std::max(
          ratio, ((trajectory.q[i] - trajectory.q[i - 1]).array().abs() / dt / velocity_limits)
                     .maxCoeff());
    }
    out.trajectory = std::move(trajectory);
    out.max_velocity_ratio = ratio;
    if (ratio <= options.velocity_scale * (1.0 + 1e-6) || attempt >= options.max_retime_iterations)
      break;
    // Too fast after smoothing: slow the whole timing down proportionally (and a little more).
    const double stretch = 1.02 * ratio / options.velocity_scale;
    for (double& t : times) t *= stretch;
  }
  out.waypoint_time_s = times;

  // Second FK back-check of every smoothed sample against the nominal TCP trajectory.
  std::vector<Pose> frames;
  Pose T_base_tcp;
  bool all_ok = true;
  for (size_t i = 0; i < out.trajectory.q.size(); ++i) {
    chain.fk_all(out.trajectory.q[i], frames, T_base_tcp);
    const Pose target = nominal_at(nominal, times, times.front() + out.trajectory.time_s[i]);
    const double position_error = translation_distance(T_base_tcp, target);
    const double rotation_error = rotation_distance(T_base_tcp, target);
    out.max_position_error_m = std::max(out.max_position_error_m, position_error);
    out.max_rotation_error_rad = std::max(out.max_rotation_error_rad, rotation_error);
    if (position_error > backcheck.backcheck_position_m ||
        rotation_error > backcheck.backcheck_rotation_rad) {
      out.infeasible_samples.push_back(static_cast<int>(i));
      all_ok = false;
    }
  }
  out.feasible = all_ok && out.max_velocity_ratio <= options.velocity_scale * (1.0 + 1e-6);
  return out;
}

}  // namespace gv2r::core
