#pragma once
// A joint trajectory for `sim replay` (and for any tool that hands one to the arm), in the
// schema of core/trajectory/joint_trajectory_file.hpp (a plan.json is read too: its
// "joint_trajectory"; so is the earlier {time_s[], q[]} form) with gripper commands:
//
//   { "joint_names": ["joint_1", ..., "joint_7"],          optional; must be the arm's order
//     "points": [ { "t": 0.0, "q": [7 numbers], "gripper": "open" },
//                 { "t": 1.5, "q": [...] },
//                 { "t": 2.0, "q": [...], "gripper": "close", "force_n": 15 } ] }
//
// t: seconds from the start of execution, strictly increasing, the first >= 0.
// q: joint positions in radians (RM75 joint_1..joint_7), within the URDF limits, and no
//    joint faster than its URDF velocity limit between consecutive points.
// gripper (optional): "open" (full opening) or "close" (with force_n newtons per finger,
//    default from the config), issued when execution reaches the point; it does not block.

#include <Eigen/Core>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "sim/model/robot_mjcf.hpp"

namespace gv2r::sim {

enum class GripperAction { kNone, kOpen, kClose };

struct TrajectoryPoint {
  double t_s = 0.0;
  Eigen::VectorXd q_rad;
  GripperAction gripper = GripperAction::kNone;
  std::optional<double> force_n;  ///< only with kClose
};

struct JointTrajectory {
  std::vector<TrajectoryPoint> points;
  double duration_s() const { return points.empty() ? 0.0 : points.back().t_s; }
  /// Joint positions at time t (linear between points, clamped to the ends).
  Eigen::VectorXd sample(double t_s) const;
};

/// Reads and validates a trajectory for `robot`. Throws core::InputError naming the file,
/// the field (e.g. "points[3].q[2]") and the problem; every problem found is reported.
JointTrajectory read_joint_trajectory(const std::filesystem::path& path,
                                      const RobotDescription& robot);

/// Writes the JSON format above (atomic write).
void write_joint_trajectory(const std::filesystem::path& path, const JointTrajectory& trajectory,
                            const RobotDescription& robot);

}  // namespace gv2r::sim
