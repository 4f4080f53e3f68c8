#include "sim/replay/joint_trajectory.hpp"

#include <cmath>
#include <cstdio>

#include "core/common/error.hpp"
#include "core/io/json_file.hpp"
#include "core/trajectory/joint_trajectory_file.hpp"

namespace gv2r::sim {
namespace {

std::string number_text(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.4g", value);
  return buffer;
}

}  // namespace

Eigen::VectorXd JointTrajectory::sample(double t_s) const {
  if (t_s <= points.front().t_s) return points.front().q_rad;
  for (size_t i = 1; i < points.size(); ++i) {
    if (t_s <= points[i].t_s) {
      const double s = (t_s - points[i - 1].t_s) / (points[i].t_s - points[i - 1].t_s);
      return points[i - 1].q_rad + s * (points[i].q_rad - points[i - 1].q_rad);
    }
  }
  return points.back().q_rad;
}

JointTrajectory read_joint_trajectory(const std::filesystem::path& path,
                                      const RobotDescription& robot) {
  const std::string file = path.string();
  const nlohmann::json doc = core::joint_trajectory_document(core::read_json_file(path), file);
  const size_t dof = robot.arm_joints.size();
  std::vector<std::string> problems;
  auto problem = [&](const std::string& field, const std::string& what) {
    problems.push_back(field + ": " + what);
  };
  JointTrajectory trajectory;
  if (doc.contains("joint_names")) {
    const auto& names = doc["joint_names"];
    bool ok = names.is_array() && names.size() == dof;
    for (size_t i = 0; ok && i < dof; ++i)
      ok = names[i].is_string() && names[i].get<std::string>() == robot.arm_joints[i].name;
    if (!ok) {
      std::string expected;
      for (const auto& j : robot.arm_joints) expected += (expected.empty() ? "" : ", ") + j.name;
      problem("joint_names", "must be [" + expected + "]");
    }
  }
  if (!doc.contains("points") || !doc["points"].is_array() || doc["points"].empty()) {
    problem("points", "missing or empty array");
  } else {
    const auto& points = doc["points"];
    for (size_t i = 0; i < points.size(); ++i) {
      const std::string at = "points[" + std::to_string(i) + "]";
      const auto& p = points[i];
      TrajectoryPoint point;
      if (!p.is_object()) {
        problem(at, "expected an object {t, q, gripper}");
        continue;
      }
      if (!p.contains("t") || !p["t"].is_number() || !std::isfinite(p["t"].get<double>())) {
        problem(at + ".t", "missing or not a finite number");
      } else {
        point.t_s = p["t"].get<double>();
        if (i == 0 && point.t_s < 0.0) problem(at + ".t", "must not be negative");
        if (!trajectory.points.empty() && point.t_s <= trajectory.points.back().t_s)
          problem(at + ".t", "must be greater than the previous point's t");
      }
      if (!p.contains("q") || !p["q"].is_array() || p["q"].size() != dof) {
        problem(at + ".q", "expected an array of " + std::to_string(dof) + " joint values (rad)");
        continue;
      }
      point.q_rad.resize(static_cast<Eigen::Index>(dof));
      bool q_ok = true;
      for (size_t j = 0; j < dof; ++j) {
        const std::string field = at + ".q[" + std::to_string(j) + "]";
        const auto& v = p["q"][j];
        if (!v.is_number() || !std::isfinite(v.get<double>())) {
          problem(field, "not a finite number");
          q_ok = false;
          continue;
        }
        const double q = v.get<double>();
        const auto& joint = robot.arm_joints[j];
        if (q < joint.lower_rad || q > joint.upper_rad) {
          problem(field, joint.name + " = " + number_text(q) + " rad is outside [" +
                             number_text(joint.lower_rad) + ", " + number_text(joint.upper_rad) +
                             "]");
          q_ok = false;
        }
        point.q_rad(static_cast<Eigen::Index>(j)) = q;
      }
      if (p.contains("gripper")) {
        const auto& g = p["gripper"];
        const std::string action = g.is_string() ? g.get<std::string>() : "";
        if (action == "open") {
          point.gripper = GripperAction::kOpen;
        } else if (action == "close") {
          point.gripper = GripperAction::kClose;
        } else {
          problem(at + ".gripper", "must be \"open\" or \"close\"");
        }
      }
      if (p.contains("force_n")) {
        const auto& f = p["force_n"];
        if (!f.is_number() || !(f.get<double>() > 0.0) || !std::isfinite(f.get<double>()))
          problem(at + ".force_n", "must be a positive number of newtons");
        else if (point.gripper != GripperAction::kClose)
          problem(at + ".force_n", "only allowed with \"gripper\": \"close\"");
        else
          point.force_n = f.get<double>();
      }
      if (q_ok && !trajectory.points.empty() && point.t_s > trajectory.points.back().t_s) {
        const auto& previous = trajectory.points.back();
        const double dt = point.t_s - previous.t_s;
        for (size_t j = 0; j < dof; ++j) {
          const auto idx = static_cast<Eigen::Index>(j);
          const double speed = std::fabs(point.q_rad(idx) - previous.q_rad(idx)) / dt;
          if (speed > robot.arm_joints[j].velocity_rad_s + 1e-9)
            problem(at + ".q[" + std::to_string(j) + "]",
                    robot.arm_joints[j].name + " moves at " + number_text(speed) +
                        " rad/s from the previous point (limit " +
                        number_text(robot.arm_joints[j].velocity_rad_s) + ")");
        }
      }
      if (q_ok) trajectory.points.push_back(std::move(point));
    }
  }
  if (!problems.empty()) {
    std::string line = file + ": ";
    for (size_t i = 0; i < problems.size() && i < 5; ++i) line += (i ? "; " : "") + problems[i];
    if (problems.size() > 5) line += "; and " + std::to_string(problems.size() - 5) + " more";
    throw core::InputError(line);
  }
  return trajectory;
}

void write_joint_trajectory(const std::filesystem::path& path, const JointTrajectory& trajectory,
                            const RobotDescription& robot) {
  nlohmann::json names = nlohmann::json::array();
  for (const auto& j : robot.arm_joints) names.push_back(j.name);
  nlohmann::json points = nlohmann::json::array();
  for (const auto& p : trajectory.points) {
    nlohmann::json point = {
        {"t", p.t_s}, {"q", std::vector<double>(p.q_rad.data(), p.q_rad.data() + p.q_rad.size())}};
    if (p.gripper == GripperAction::kOpen) point["gripper"] = "open";
    if (p.gripper == GripperAction::kClose) point["gripper"] = "close";
    if (p.force_n) point["force_n"] = *p.force_n;
    points.push_back(point);
  }
  core::write_json_file(path, {{"joint_names", names}, {"points", points}});
}

}  // namespace gv2r::sim
