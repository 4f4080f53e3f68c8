#pragma once
// The joint-trajectory schema that `plan` writes (plan.json's "joint_trajectory"), `sim replay`
// reads and `export` converts:
//
//   { "joint_names": ["joint_1", ..., "joint_7"],
//     "points": [ { "t": 0.0, "q": [7 numbers] }, { "t": 0.02, "q": [...] }, ... ] }
//
// t: seconds from the start of the trajectory, strictly increasing, the first >= 0;
// q: joint positions in radians, in joint_names order. A point may also carry "gripper" and
// "force_n" (sim/replay/joint_trajectory.hpp). Readers take the schema itself, a whole
// plan.json (its "joint_trajectory" member), and the earlier {"time_s": [...], "q": [[...]]}
// form of plan.json's trajectory.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/trajectory/joint_smoothing.hpp"

namespace gv2r::core {

/// {"joint_names", "points": [{t, q}]} of `trajectory`.
nlohmann::json joint_trajectory_to_json(const std::vector<std::string>& joint_names,
                                        const JointTrajectory& trajectory);

/// `doc` as the schema above: doc itself when it has "points", plan.json's "joint_trajectory"
/// (with the plan's joint_names when the member has none), or the {time_s, q} form converted
/// to points. Throws InputError naming `file` when `doc` holds no trajectory, or is a plan
/// that is not feasible.
nlohmann::json joint_trajectory_document(const nlohmann::json& doc, const std::string& file);

struct NamedJointTrajectory {
  std::vector<std::string> joint_names;  ///< empty when the file names none
  JointTrajectory trajectory;
};

/// Reads a file in any of the forms above and checks it: at least one point, t finite, >= 0
/// and strictly increasing, every q the same length (that of joint_names when given) and
/// finite. Throws InputError naming the file and the fields.
NamedJointTrajectory read_joint_trajectory_file(const std::filesystem::path& path);

}  // namespace gv2r::core
