#pragma once
// Joint-space smoothing of a timed waypoint sequence (the paper's CubicSpline + Savitzky-Golay
// step) followed by the second FK back-check against the nominal TCP trajectory:
//   1. a cubic spline through the waypoints (at rest at both ends), sampled every
//      output_period_s;
//   2. a Savitzky-Golay filter over those samples (core/geometry/savitzky_golay.hpp);
//   3. clamping to the joint limits, then the peak joint speed is measured; when it exceeds
//      velocity_scale * the URDF limit, the timing is stretched and 1-2 repeat;
//   4. every sample's FK is compared with the nominal TCP pose at that time (translation
//      linear, rotation slerp between the neighbouring frames).

#include <Eigen/Core>
#include <vector>

#include "core/kinematics/ik_solver.hpp"
#include "core/kinematics/kinematic_chain.hpp"
#include "core/trajectory/tcp_induction.hpp"

namespace gv2r::core {

/// Joint positions at increasing times (seconds, the first at 0).
struct JointTrajectory {
  std::vector<double> time_s;
  std::vector<Eigen::VectorXd> q;
};

struct SmoothingOptions {
  double output_period_s = 0.02;  ///< sample period of the smoothed trajectory
  int window = 15;                ///< Savitzky-Golay window (odd, samples)
  int order = 3;                  ///< Savitzky-Golay polynomial order
  double velocity_scale = 0.5;    ///< allowed fraction of the URDF velocity limits
  int max_retime_iterations = 5;  ///< timing stretches when smoothing overshoots the limit
  bool operator==(const SmoothingOptions&) const = default;
};

struct SmoothedTrajectory {
  JointTrajectory trajectory;
  std::vector<double> waypoint_time_s;  ///< the waypoints' times after any stretching
  std::vector<int> infeasible_samples;  ///< samples failing the FK back-check
  double max_position_error_m = 0.0;    ///< worst back-check errors over the samples
  double max_rotation_error_rad = 0.0;
  double max_velocity_ratio = 0.0;  ///< peak |dq_j/dt| / v_j (URDF limit) over the samples
  bool feasible = false;            ///< back-check holds everywhere and max_velocity_ratio <= scale
};

/// `nominal` and `waypoints` are per frame (same length, >= 1); `waypoint_time_s` from
/// time_parameterise(). Throws InputError when the lengths differ or the options are invalid.
SmoothedTrajectory smooth_joint_trajectory(const KinematicChain& chain,
                                           const TcpTrajectory& nominal,
                                           const std::vector<Eigen::VectorXd>& waypoints,
                                           const std::vector<double>& waypoint_time_s,
                                           const SmoothingOptions& options,
                                           const IkOptions& backcheck);

}  // namespace gv2r::core
