// `genvid2robot export`: a joint trajectory (plan.json, or a file in the schema of
// core/trajectory/joint_trajectory_file.hpp) as CSV or as a ROS 2 JointTrajectory in YAML.

#include <fstream>
#include <iostream>

#include "apps/genvid2robot/command_registry.hpp"
#include "core/common/error.hpp"
#include "core/kinematics/kinematic_chain.hpp"
#include "core/trajectory/joint_trajectory_file.hpp"
#include "core/trajectory/trajectory_export.hpp"

namespace gv2r::app {
namespace {

struct ExportOptions {
  std::string plan, format, out;
  std::string urdf = core::KinematicChain::default_urdf_path().string();
};

std::string joined(const std::vector<std::string>& names) {
  std::string text;
  for (const auto& name : names) text += (text.empty() ? "" : ", ") + name;
  return text;
}

int run_export(const ExportOptions& options) {
  const auto chain = core::KinematicChain::from_urdf_file(options.urdf);
  const std::vector<std::string> names = chain.joint_names();
  const auto file = core::read_joint_trajectory_file(options.plan);
  core::require_input(file.joint_names.empty() || file.joint_names == names,
                      options.plan + ": joint_names [" + joined(file.joint_names) +
                          "] are not the joints of " + options.urdf + " [" + joined(names) + "]");
  const auto dof = static_cast<Eigen::Index>(names.size());
  core::require_input(file.trajectory.q.front().size() == dof,
                      options.plan + ": points[].q has " +
                          std::to_string(file.trajectory.q.front().size()) + " values, " +
                          options.urdf + " has " + std::to_string(dof) + " joints");
  const std::string text = options.format == "csv"
                               ? core::joint_trajectory_csv(file.trajectory)
                               : core::ros2_joint_trajectory_yaml(names, file.trajectory);
  std::ofstream out(options.out);
  out << text;
  out.close();
  core::require_input(out.good(), options.out + ": cannot write");
  std::cout << "export: " << file.trajectory.q.size() << " points, "
            << file.trajectory.time_s.back() << " s (" << options.format << ") -> " << options.out
            << "\n";
  return 0;
}

const bool kRegistered = register_command(
    {"export", [](CLI::App& app) -> std::function<int()> {
       auto options = std::make_shared<ExportOptions>();
       auto* cmd = app.add_subcommand(
           "export",
           "Write a joint trajectory (plan.json from `plan`, or {joint_names, points [{t, q}]}) "
           "as CSV (header time_s,q1..q7; seconds, radians) or as a ROS 2 "
           "trajectory_msgs/JointTrajectory in YAML (joint_names from the URDF, positions, "
           "velocities by finite differences, time_from_start {sec, nanosec})");
       cmd->add_option("--plan", options->plan, "plan.json or a joint-trajectory file")->required();
       cmd->add_option("--format", options->format, "csv | ros2")
           ->required()
           ->check(CLI::IsMember({"csv", "ros2"}));
       cmd->add_option("--out", options->out, "Output file")->required();
       cmd->add_option("--urdf", options->urdf, "Robot description (joint names)")
           ->capture_default_str();
       return [options] { return run_export(*options); };
     }});

}  // namespace
}  // namespace gv2r::app
