#pragma once
// Why an IK target is infeasible, in terms a user can act on (`robot ik`): a non-finite
// target; a target out of reach (its distance from the shoulder vs the arm's reach from it);
// joints the best solution holds at or beyond their limits; else the FK back-check's errors.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/geometry/pose.hpp"
#include "core/kinematics/ik_solver.hpp"
#include "core/kinematics/kinematic_chain.hpp"

namespace gv2r::core {

struct JointAtLimit {
  std::string joint;
  double q_rad = 0.0;
  double limit_rad = 0.0;
  bool upper = false;  ///< which limit
};

struct IkDiagnosis {
  /// "feasible", "non_finite", "out_of_reach", "joint_limit" or "back_check".
  std::string cause = "feasible";
  std::string explanation;  ///< one line; empty when feasible
  /// The shoulder: the origin of the second joint (a 7-DoF arm's shoulder pitch) at the best
  /// solution; the reach: the most the tip can be from it (the sum of the later offsets).
  std::string shoulder_joint;
  double shoulder_distance_m = 0.0;
  double reach_from_shoulder_m = 0.0;
  std::vector<JointAtLimit> at_limits;  ///< joints of the best solution within 1e-3 rad of a limit
  nlohmann::json to_json() const;
};

/// Diagnoses `result` (solve_ik / solve_ik_multistart of `target`).
IkDiagnosis diagnose_ik(const KinematicChain& chain, const Pose& target, const IkResult& result);

}  // namespace gv2r::core
