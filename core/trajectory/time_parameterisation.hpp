#pragma once
// Timing of a joint-space waypoint sequence that respects the joint velocity limits: each
// segment takes the nominal frame period, stretched when any joint would otherwise exceed
// velocity_scale * its URDF velocity limit (moving linearly between the waypoints).

#include <Eigen/Core>
#include <vector>

namespace gv2r::core {

/// Waypoint times in seconds, starting at 0:
///   t_{k+1} = t_k + max(frame_period_s, max_j |q_{k+1,j} - q_{k,j}| / (velocity_scale v_j)).
/// Throws InputError when frame_period_s <= 0, velocity_scale is not in (0, 1], a velocity
/// limit is not positive, or the sizes differ.
std::vector<double> time_parameterise(const std::vector<Eigen::VectorXd>& waypoints,
                                      const Eigen::VectorXd& velocity_limits_rad_s,
                                      double frame_period_s, double velocity_scale);

}  // namespace gv2r::core
