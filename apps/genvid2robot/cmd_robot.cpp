// `genvid2robot robot fk|ik`: the RM75 model from the URDF.
//   robot fk --joints q1,...,q7 [--link NAME]      -> {"T_base_link":[16 numbers row-major]}
//   robot ik --pose x,y,z,qw,qx,qy,qz [--quat-order wxyz|xyzw] [--seed-joints q1,...,q7]
//                                                  -> joints and FK back-check errors; exit 3
//                                                     when the pose is not IK-feasible, with why
//                                                     ("reason", "diagnosis": out of reach from
//                                                     the shoulder, joints at their limits, or
//                                                     the back-check's errors)
// Radians in, metres out; poses in the base frame (base_link), the TCP by default: the
// configured offset robot.tcp_offset_m from the flange (robot.flange_link, default the last link
// of the chain), so the vendor's rm_75.urdf works as it is.

#include <algorithm>
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "apps/genvid2robot/command_registry.hpp"
#include "core/common/error.hpp"
#include "core/kinematics/ik_diagnosis.hpp"
#include "core/kinematics/ik_solver.hpp"
#include "core/kinematics/kinematic_chain.hpp"

namespace gv2r::app {
namespace {

struct RobotOptions {
  std::string urdf = core::KinematicChain::default_urdf_path().string();
  std::string joints, link, pose, seed_joints;
  std::string quat_order = "wxyz";
  ConfigOptions config;
};

// "a,b,c" -> numbers; InputError naming the option on anything else.
std::vector<double> parse_numbers(const std::string& text, const std::string& option) {
  std::vector<double> values;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ',')) {
    size_t used = 0;
    double value = 0.0;
    try {
      value = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    while (used < item.size() && std::isspace(static_cast<unsigned char>(item[used]))) ++used;
    core::require_input(used > 0 && used == item.size() && std::isfinite(value),
                        option + ": '" + item + "' is not a number");
    values.push_back(value);
  }
  if (!text.empty() && text.back() == ',') throw core::InputError(option + ": trailing comma");
  return values;
}

// Joint vector of the chain's size, within its limits.
Eigen::VectorXd parse_joints(const core::KinematicChain& chain, const std::string& text,
                             const std::string& option) {
  const std::vector<double> values = parse_numbers(text, option);
  core::require_input(static_cast<int>(values.size()) == chain.dof(),
                      option + ": expected " + std::to_string(chain.dof()) +
                          " comma-separated joint values (radians), got " +
                          std::to_string(values.size()));
  const Eigen::VectorXd q = Eigen::Map<const Eigen::VectorXd>(values.data(), chain.dof());
  if (const auto joint = chain.limit_violation(q)) {
    const auto& j = *std::find_if(chain.joints().begin(), chain.joints().end(),
                                  [&](const core::ChainJoint& c) { return c.name == *joint; });
    const int i = static_cast<int>(&j - chain.joints().data());
    std::ostringstream message;
    message << option << ": joint '" << j.name << "' = " << q[i] << " rad is outside its limits ["
            << j.lower_rad << ", " << j.upper_rad << "]";
    throw core::InputError(message.str());
  }
  return q;
}

nlohmann::json row_major(const core::Pose& T) { return core::pose_to_row_major(T); }

// The chain of --urdf with the configured TCP; what the URDF holds unused goes to stderr.
core::KinematicChain load_chain(const RobotOptions& o, const core::Config& config) {
  auto chain = core::KinematicChain::from_urdf_file(o.urdf, core::ToolFrame::from_config(config));
  for (const std::string& warning : chain.warnings()) std::cerr << "warning: " << warning << "\n";
  return chain;
}

int run_fk(const RobotOptions& o) {
  const auto chain = load_chain(o, o.config.resolve());
  const Eigen::VectorXd q = parse_joints(chain, o.joints, "--joints");
  const core::Pose T = o.link.empty() ? chain.fk(q) : chain.fk(q, o.link);
  std::cout << nlohmann::json{{"T_base_link", row_major(T)}}.dump() << "\n";
  return 0;
}

int run_ik(const RobotOptions& o) {
  const core::Config config = o.config.resolve();
  const auto chain = load_chain(o, config);
  core::require_input(o.quat_order == "wxyz" || o.quat_order == "xyzw",
                      "--quat-order " + o.quat_order + ": expected wxyz or xyzw");
  const bool ros = o.quat_order == "xyzw";
  const std::string layout = ros ? "x,y,z,qx,qy,qz,qw" : "x,y,z,qw,qx,qy,qz";
  const std::vector<double> pose = parse_numbers(o.pose, "--pose");
  core::require_input(pose.size() == 7, "--pose: expected 7 comma-separated numbers " + layout +
                                            " (--quat-order " + o.quat_order + "), got " +
                                            std::to_string(pose.size()));
  const Eigen::Quaterniond rotation = ros ? Eigen::Quaterniond(pose[6], pose[3], pose[4], pose[5])
                                          : Eigen::Quaterniond(pose[3], pose[4], pose[5], pose[6]);
  std::ostringstream norm;
  norm << rotation.norm();
  core::require_input(std::abs(rotation.norm() - 1.0) < 1e-3,
                      "--pose: the quaternion (" + layout.substr(6) + ", --quat-order " +
                          o.quat_order + ") must have unit norm, got norm " + norm.str());
  const core::Pose target = core::make_pose({pose[0], pose[1], pose[2]}, rotation);
  Eigen::VectorXd seed;
  if (!o.seed_joints.empty()) {
    seed = parse_joints(chain, o.seed_joints, "--seed-joints");
  } else {
    const auto home = config.get<std::vector<double>>("ik.home_joints_rad");
    core::require_input(
        static_cast<int>(home.size()) == chain.dof(),
        "config: ik.home_joints_rad must have " + std::to_string(chain.dof()) + " values");
    seed = chain.clamp_to_limits(Eigen::Map<const Eigen::VectorXd>(home.data(), chain.dof()));
  }
  const core::IkOptions options = core::IkOptions::from_config(config);
  core::IkWorkspace workspace(chain);
  const core::IkResult result =
      core::solve_ik_multistart(chain, target, seed, config.get<int>("ik.restarts"),
                                config.get<uint64_t>("ik.seed"), options, workspace);
  const core::IkDiagnosis diagnosis = core::diagnose_ik(chain, target, result);
  const nlohmann::json out = {
      {"joint_names", chain.joint_names()},
      {"joints", std::vector<double>(result.q.data(), result.q.data() + result.q.size())},
      {"feasible", result.feasible},
      {"converged", result.converged},
      {"position_error_m", result.position_error_m},
      {"rotation_error_rad", result.rotation_error_rad},
      {"reason", result.feasible ? nlohmann::json(nullptr) : nlohmann::json(diagnosis.explanation)},
      {"diagnosis", diagnosis.to_json()},
      {"T_base_link", row_major(chain.fk(result.q))}};
  std::cout << out.dump() << "\n";
  if (!result.feasible)
    std::cerr << "ik: infeasible (" << diagnosis.cause << "): " << diagnosis.explanation << "\n";
  return result.feasible ? 0 : 3;
}

const bool kRegistered = register_command(
    {"robot", [](CLI::App& app) -> std::function<int()> {
       auto options = std::make_shared<RobotOptions>();
       auto* robot =
           app.add_subcommand("robot",
                              "The RM75 model (URDF): forward and inverse kinematics. Radians and "
                              "metres, poses in the base frame; `robot ik --pose` takes "
                              "x,y,z,qw,qx,qy,qz (scalar first) or, with --quat-order xyzw, "
                              "ROS's x,y,z,qx,qy,qz,qw");
       robot->require_subcommand(1);
       auto* fk = robot->add_subcommand(
           "fk", "Forward kinematics: prints {\"T_base_link\":[16 numbers, row-major]}");
       fk->add_option("--joints", options->joints, "Joint angles q1,...,q7 in radians")->required();
       fk->add_option("--link", options->link,
                      "Link to report (default: the TCP, 'tcp': robot.tcp_offset_m from the "
                      "flange link)");
       fk->add_option("--urdf", options->urdf, "Robot description")->capture_default_str();
       options->config.add_to(*fk);
       auto* ik = robot->add_subcommand(
           "ik",
           "Inverse kinematics with the FK back-check: prints JSON with the joints and errors; "
           "exit 3 when the pose is not feasible, saying why (\"reason\", \"diagnosis\" and a "
           "line on stderr): out of reach (the target's distance from the shoulder vs the "
           "arm's reach from it), joints held at their limits, or the back-check's errors "
           "(thresholds ik.backcheck_*)");
       ik->add_option("--pose", options->pose,
                      "TCP pose in the base frame, metres and a unit quaternion: "
                      "x,y,z,qw,qx,qy,qz (scalar first, the default --quat-order wxyz) or "
                      "x,y,z,qx,qy,qz,qw with --quat-order xyzw (ROS geometry_msgs order)")
           ->required();
       ik->add_option("--quat-order", options->quat_order,
                      "Order of the quaternion in --pose: wxyz (scalar first) or xyzw (ROS)")
           ->capture_default_str();
       ik->add_option("--seed-joints", options->seed_joints,
                      "Initial joints q1,...,q7 (radians); default ik.home_joints_rad");
       ik->add_option("--urdf", options->urdf, "Robot description")->capture_default_str();
       options->config.add_to(*ik);
       return [options, fk, ik] {
         if (fk->parsed()) return run_fk(*options);
         if (ik->parsed()) return run_ik(*options);
         return 2;
       };
     }});

}  // namespace
}  // namespace gv2r::app
