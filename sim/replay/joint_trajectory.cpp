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

// Reads and checks the points of a trajectory file against the robot, collecting every problem
// (each naming its field) to report them at once.
class TrajectoryReader {
 public:
  explicit TrajectoryReader(const RobotDescription& robot)
      : robot_(robot), dof_(robot.arm_joints.size()) {}

  JointTrajectory read(const nlohmann::json& doc, const std::string& file) {
    if (doc.contains("joint_names")) check_joint_names(doc["joint_names"]);
    if (!doc.contains("points") || !doc["points"].is_array() || doc["points"].empty()) {
      problem("points", "missing or empty array");
    } else {
      const auto& points = doc["points"];
      for (size_t i = 0; i < points.size(); ++i) read_point(points[i], i);
    }
    if (!problems_.empty()) throw_problems(file);
    return std::move(trajectory_);
  }

 private:
  void problem(const std::string& field, const std::string& what) {
    problems_.push_back(field + ": " + what);
  }

  void check_joint_names(const nlohmann::json& names) {
    bool ok = names.is_array() && names.size() == dof_;
    for (size_t i = 0; ok && i < dof_; ++i)
      ok = names[i].is_string() && names[i].get<std::string>() == robot_.arm_joints[i].name;
    if (!ok) {
      std::string expected;
      for (const auto& j : robot_.arm_joints) expected += (expected.empty() ? "" : ", ") + j.name;
      problem("joint_names", "must be [" + expected + "]");
    }
  }

  void read_point(const nlohmann::json& p, size_t i) {
    const std::string at = "points[" + std::to_string(i) + "]";
    TrajectoryPoint point;
    if (!p.is_object()) {
      problem(at, "expected an object {t, q, gripper}");
      return;
    }
    read_time(p, i, at, point);
    if (!p.contains("q") || !p["q"].is_array() || p["q"].size() != dof_) {
      problem(at + ".q", "expected an array of " + std::to_string(dof_) + " joint values (rad)");
      return;
    }
    const bool q_ok = read_joint_values(p["q"], at, point);
    if (p.contains("gripper")) read_gripper(p["gripper"], at, point);
    if (p.contains("force_n")) read_force(p["force_n"], at, point);
    if (q_ok && !trajectory_.points.empty() && point.t_s > trajectory_.points.back().t_s)
      check_speeds(point, at);
    if (q_ok) trajectory_.points.push_back(std::move(point));
  }

  void read_time(const nlohmann::json& p, size_t i, const std::string& at, TrajectoryPoint& point) {
    if (!p.contains("t") || !p["t"].is_number() || !std::isfinite(p["t"].get<double>())) {
      problem(at + ".t", "missing or not a finite number");
      return;
    }
    point.t_s = p["t"].get<double>();
    if (i == 0 && point.t_s < 0.0) problem(at + ".t", "must not be negative");
    if (!trajectory_.points.empty() && point.t_s <= trajectory_.points.back().t_s)
      problem(at + ".t", "must be greater than the previous point's t");
  }

  // Returns false when a value is not a finite number within its joint's limits.
  bool read_joint_values(const nlohmann::json& values, const std::string& at,
                         TrajectoryPoint& point) {
    point.q_rad.resize(static_cast<Eigen::Index>(dof_));
    bool q_ok = true;
    for (size_t j = 0; j < dof_; ++j) {
      const std::string field = at + ".q[" + std::to_string(j) + "]";
      const auto& v = values[j];
      if (!v.is_number() || !std::isfinite(v.get<double>())) {
        problem(field, "not a finite number");
        q_ok = false;
        continue;
      }
      const double q = v.get<double>();
      const auto& joint = robot_.arm_joints[j];
      if (q < joint.lower_rad || q > joint.upper_rad) {
        problem(field, joint.name + " = " + number_text(q) + " rad is outside [" +
                           number_text(joint.lower_rad) + ", " + number_text(joint.upper_rad) +
                           "]");
        q_ok = false;
      }
      point.q_rad(static_cast<Eigen::Index>(j)) = q;
    }
    return q_ok;
  }

  void read_gripper(const nlohmann::json& g, const std::string& at, TrajectoryPoint& point) {
    const std::string action = g.is_string() ? g.get<std::string>() : "";
    if (action == "open") {
      point.gripper = GripperAction::kOpen;
    } else if (action == "close") {
      point.gripper = GripperAction::kClose;
    } else {
      problem(at + ".gripper", "must be \"open\" or \"close\"");
    }
  }

  void read_force(const nlohmann::json& f, const std::string& at, TrajectoryPoint& point) {
    if (!f.is_number() || !(f.get<double>() > 0.0) || !std::isfinite(f.get<double>()))
      problem(at + ".force_n", "must be a positive number of newtons");
    else if (point.gripper != GripperAction::kClose)
      problem(at + ".force_n", "only allowed with \"gripper\": \"close\"");
    else
      point.force_n = f.get<double>();
  }

  // Each joint's speed from the previous point must stay within its velocity limit.
  void check_speeds(const TrajectoryPoint& point, const std::string& at) {
    const auto& previous = trajectory_.points.back();
    const double dt = point.t_s - previous.t_s;
    for (size_t j = 0; j < dof_; ++j) {
      const auto idx = static_cast<Eigen::Index>(j);
      const double speed = std::fabs(point.q_rad(idx) - previous.q_rad(idx)) / dt;
      if (speed > robot_.arm_joints[j].velocity_rad_s + 1e-9)
        problem(at + ".q[" + std::to_string(j) + "]",
                robot_.arm_joints[j].name + " moves at " + number_text(speed) +
                    " rad/s from the previous point (limit " +
                    number_text(robot_.arm_joints[j].velocity_rad_s) + ")");
    }
  }

  // The first five problems, and how many more there are.
  [[noreturn]] void throw_problems(const std::string& file) const {
    std::string line = file + ": ";
    for (size_t i = 0; i < problems_.size() && i < 5; ++i) line += (i ? "; " : "") + problems_[i];
    if (problems_.size() > 5) line += "; and " + std::to_string(problems_.size() - 5) + " more";
    throw core::InputError(line);
  }

  const RobotDescription& robot_;
  const size_t dof_;
  std::vector<std::string> problems_;
  JointTrajectory trajectory_;
};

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
  return TrajectoryReader(robot).read(doc, file);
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
