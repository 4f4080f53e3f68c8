#pragma once
// A joint trajectory in formats other tools open:
//   CSV: a header "time_s,q1,...,qN", then one row per point (seconds, radians);
//   ROS 2 trajectory_msgs/JointTrajectory as YAML, loadable with yaml.safe_load into the
//   message's fields: header, joint_names, points[] {positions, velocities (finite
//   differences), accelerations [], effort [], time_from_start {sec, nanosec}}.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "core/trajectory/joint_smoothing.hpp"

namespace gv2r::core {

/// builtin_interfaces/Duration.
struct RosDuration {
  std::int32_t sec = 0;
  std::uint32_t nanosec = 0;  ///< 0 .. 999999999
};

/// `seconds` (>= 0) rounded to the nearest nanosecond.
RosDuration ros_duration(double seconds);

/// dq/dt per point: central differences inside, one-sided at the ends, zero for one point.
std::vector<Eigen::VectorXd> finite_difference_velocities(const JointTrajectory& trajectory);

/// The CSV text described above.
std::string joint_trajectory_csv(const JointTrajectory& trajectory);

/// The JointTrajectory YAML described above (every number written with a decimal point, so
/// that float64 fields load as floats).
std::string ros2_joint_trajectory_yaml(const std::vector<std::string>& joint_names,
                                       const JointTrajectory& trajectory);

}  // namespace gv2r::core
