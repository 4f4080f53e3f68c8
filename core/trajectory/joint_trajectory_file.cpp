#include "core/trajectory/joint_trajectory_file.hpp"

#include <cmath>

#include "core/common/error.hpp"
#include "core/io/json_file.hpp"

namespace gv2r::core {
namespace {

// The earlier form of plan.json's trajectory: parallel arrays time_s[] and q[][].
nlohmann::json points_from_parallel_arrays(const nlohmann::json& doc, const std::string& file) {
  const auto& times = doc["time_s"];
  const auto& q = doc["q"];
  require_input(times.is_array() && q.is_array() && times.size() == q.size(),
                file + ": time_s and q must be arrays of the same length");
  nlohmann::json points = nlohmann::json::array();
  for (std::size_t i = 0; i < times.size(); ++i) points.push_back({{"t", times[i]}, {"q", q[i]}});
  return points;
}

bool is_finite_number(const nlohmann::json& value) {
  return value.is_number() && std::isfinite(value.get<double>());
}

}  // namespace

nlohmann::json joint_trajectory_to_json(const std::vector<std::string>& joint_names,
                                        const JointTrajectory& trajectory) {
  nlohmann::json points = nlohmann::json::array();
  for (std::size_t i = 0; i < trajectory.time_s.size() && i < trajectory.q.size(); ++i) {
    const Eigen::VectorXd& q = trajectory.q[i];
    points.push_back(
        {{"t", trajectory.time_s[i]}, {"q", std::vector<double>(q.data(), q.data() + q.size())}});
  }
  return {{"joint_names", joint_names}, {"points", points}};
}

nlohmann::json joint_trajectory_document(const nlohmann::json& doc, const std::string& file) {
  require_input(doc.is_object(), file + ": expected a JSON object with a 'points' array");
  if (doc.contains("points")) return doc;
  if (doc.contains("joint_trajectory")) {  // a whole plan.json
    if (doc.contains("feasible") && doc["feasible"] == false) {
      const auto& failure = doc.value("failure", nlohmann::json());
      throw InputError(file + ": the plan is not feasible (failure: " +
                       (failure.is_string() ? failure.get<std::string>() : "unknown") +
                       "); it has no trajectory to execute");
    }
    nlohmann::json trajectory = joint_trajectory_document(doc["joint_trajectory"], file);
    if (!trajectory.contains("joint_names") && doc.contains("joint_names"))
      trajectory["joint_names"] = doc["joint_names"];
    return trajectory;
  }
  if (doc.contains("time_s") && doc.contains("q")) {
    nlohmann::json converted = {{"points", points_from_parallel_arrays(doc, file)}};
    if (doc.contains("joint_names")) converted["joint_names"] = doc["joint_names"];
    return converted;
  }
  return doc;  // the readers report the missing points
}

NamedJointTrajectory read_joint_trajectory_file(const std::filesystem::path& path) {
  const std::string file = path.string();
  const nlohmann::json doc = joint_trajectory_document(read_json_file(path), file);
  NamedJointTrajectory result;
  if (doc.contains("joint_names")) {
    const auto& names = doc["joint_names"];
    bool ok = names.is_array();
    for (std::size_t i = 0; ok && i < names.size(); ++i) ok = names[i].is_string();
    require_input(ok, file + ": joint_names must be an array of strings");
    result.joint_names = names.get<std::vector<std::string>>();
  }
  const auto& points = doc.value("points", nlohmann::json());
  require_input(points.is_array() && !points.empty(), file + ": points: missing or empty array");
  std::size_t dof = result.joint_names.size();
  for (std::size_t i = 0; i < points.size(); ++i) {
    const std::string at = file + ": points[" + std::to_string(i) + "]";
    const auto& p = points[i];
    require_input(p.is_object() && p.contains("t") && is_finite_number(p["t"]),
                  at + ".t: missing or not a finite number");
    const double t = p["t"].get<double>();
    require_input(t >= 0.0 && (i == 0 || t > result.trajectory.time_s.back()),
                  at + ".t: must be >= 0 and greater than the previous point's t");
    const auto& q = p.value("q", nlohmann::json());
    if (dof == 0 && q.is_array()) dof = q.size();
    require_input(q.is_array() && q.size() == dof && dof > 0,
                  at + ".q: expected an array of " + std::to_string(dof) + " joint values (rad)");
    Eigen::VectorXd joints(static_cast<Eigen::Index>(dof));
    for (std::size_t j = 0; j < dof; ++j) {
      require_input(is_finite_number(q[j]),
                    at + ".q[" + std::to_string(j) + "]: not a finite number");
      joints(static_cast<Eigen::Index>(j)) = q[j].get<double>();
    }
    result.trajectory.time_s.push_back(t);
    result.trajectory.q.push_back(std::move(joints));
  }
  return result;
}

}  // namespace gv2r::core
