#include "core/trajectory/trajectory_export.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace gv2r::core {
namespace {

// Fixed notation with at most 9 decimals and at least one ("0.0", "-1.25"): YAML 1.1 readers
// load it as a float, never as an integer or a string.
std::string decimal(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.9f", value);
  std::string text = buffer;
  const auto last = text.find_last_not_of('0');
  text.erase(text[last] == '.' ? last + 2 : last + 1);
  return text == "-0.0" ? "0.0" : text;
}

std::string decimal_list(const Eigen::VectorXd& values) {
  std::string text = "[";
  for (Eigen::Index i = 0; i < values.size(); ++i) text += (i ? ", " : "") + decimal(values(i));
  return text + "]";
}

}  // namespace

RosDuration ros_duration(double seconds) {
  const auto total = static_cast<std::int64_t>(std::llround(seconds * 1e9));
  RosDuration duration;
  duration.sec = static_cast<std::int32_t>(total / 1000000000);
  duration.nanosec = static_cast<std::uint32_t>(total % 1000000000);
  return duration;
}

std::vector<Eigen::VectorXd> finite_difference_velocities(const JointTrajectory& trajectory) {
  const auto& t = trajectory.time_s;
  const auto& q = trajectory.q;
  const std::size_t n = q.size();
  std::vector<Eigen::VectorXd> velocities(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (n == 1) {
      velocities[i] = Eigen::VectorXd::Zero(q[i].size());
      continue;
    }
    const std::size_t before = i == 0 ? 0 : i - 1;
    const std::size_t after = i + 1 == n ? i : i + 1;
    velocities[i] = (q[after] - q[before]) / (t[after] - t[before]);
  }
  return velocities;
}

std::string joint_trajectory_csv(const JointTrajectory& trajectory) {
  std::ostringstream out;
  const Eigen::Index dof = trajectory.q.empty() ? 0 : trajectory.q.front().size();
  out << "time_s";
  for (Eigen::Index j = 0; j < dof; ++j) out << ",q" << j + 1;
  out << "\n";
  for (std::size_t i = 0; i < trajectory.q.size(); ++i) {
    out << decimal(trajectory.time_s[i]);
    for (Eigen::Index j = 0; j < dof; ++j) out << "," << decimal(trajectory.q[i](j));
    out << "\n";
  }
  return out.str();
}

std::string ros2_joint_trajectory_yaml(const std::vector<std::string>& joint_names,
                                       const JointTrajectory& trajectory) {
  std::ostringstream out;
  out << "# trajectory_msgs/msg/JointTrajectory (radians, rad/s, seconds)\n"
      << "header:\n  stamp:\n    sec: 0\n    nanosec: 0\n  frame_id: \"\"\n"
      << "joint_names: [";
  for (std::size_t j = 0; j < joint_names.size(); ++j)
    out << (j ? ", " : "") << '"' << joint_names[j] << '"';
  out << "]\npoints:\n";
  const auto velocities = finite_difference_velocities(trajectory);
  for (std::size_t i = 0; i < trajectory.q.size(); ++i) {
    const RosDuration time = ros_duration(trajectory.time_s[i]);
    out << "  - positions: " << decimal_list(trajectory.q[i]) << "\n"
        << "    velocities: " << decimal_list(velocities[i]) << "\n"
        << "    accelerations: []\n    effort: []\n"
        << "    time_from_start:\n      sec: " << time.sec << "\n      nanosec: " << time.nanosec
        << "\n";
  }
  return out.str();
}

}  // namespace gv2r::core
