#include "core/kinematics/ik_diagnosis.hpp"

#include <cmath>
#include <cstdio>

namespace gv2r::core {
namespace {

constexpr double kAtLimitRad = 1e-3;
constexpr double kReachToleranceM = 1e-6;  // the stretched arm reaches exactly its reach

std::string format(const char* pattern, double value) {
  char text[64];
  std::snprintf(text, sizeof(text), pattern, value);
  return text;
}

// Joint origins in the base frame at q (the child link frames of the joints), then the tip.
std::vector<Eigen::Vector3d> joint_origins(const KinematicChain& chain, const Eigen::VectorXd& q) {
  std::vector<Eigen::Vector3d> points;
  for (const ChainJoint& joint : chain.joints())
    points.push_back(chain.fk(q, joint.child_link).translation());
  points.push_back(chain.fk(q).translation());
  return points;
}

std::string limits_text(const std::vector<JointAtLimit>& at_limits) {
  std::string text;
  for (const JointAtLimit& j : at_limits) {
    char item[160];
    std::snprintf(item, sizeof(item), "%s'%s' at its %s limit %.4f rad (q %.4f)",
                  text.empty() ? "" : ", ", j.joint.c_str(), j.upper ? "upper" : "lower",
                  j.limit_rad, j.q_rad);
    text += item;
  }
  return text;
}

}  // namespace

nlohmann::json IkDiagnosis::to_json() const {
  nlohmann::json limits = nlohmann::json::array();
  for (const JointAtLimit& j : at_limits)
    limits.push_back({{"joint", j.joint},
                      {"q_rad", j.q_rad},
                      {"limit_rad", j.limit_rad},
                      {"limit", j.upper ? "upper" : "lower"}});
  nlohmann::json shoulder = nullptr;
  if (!shoulder_joint.empty())
    shoulder = {
        {"joint", shoulder_joint},
        {"distance_m", std::isfinite(shoulder_distance_m) ? nlohmann::json(shoulder_distance_m)
                                                          : nlohmann::json(nullptr)},
        {"reach_m", reach_from_shoulder_m}};
  return {{"cause", cause},
          {"explanation", explanation},
          {"shoulder", shoulder},
          {"joints_at_limits", limits}};
}

IkDiagnosis diagnose_ik(const KinematicChain& chain, const Pose& target, const IkResult& result) {
  IkDiagnosis d;
  const Eigen::VectorXd& q = result.q;
  for (int i = 0; i < chain.dof(); ++i) {
    const ChainJoint& joint = chain.joints()[static_cast<size_t>(i)];
    if (q[i] >= joint.upper_rad - kAtLimitRad)
      d.at_limits.push_back({joint.name, q[i], joint.upper_rad, true});
    if (q[i] <= joint.lower_rad + kAtLimitRad)
      d.at_limits.push_back({joint.name, q[i], joint.lower_rad, false});
  }
  // The shoulder: the origin of the second joint (a 7-DoF arm's shoulder pitch; the first
  // joint's own origin when the chain has one joint).
  const std::vector<Eigen::Vector3d> points = joint_origins(chain, q);
  const size_t shoulder = chain.dof() >= 2 ? 1 : 0;
  d.shoulder_joint = chain.joints()[shoulder].name;
  for (size_t i = shoulder; i + 1 < points.size(); ++i)
    d.reach_from_shoulder_m += (points[i + 1] - points[i]).norm();
  d.shoulder_distance_m = (target.translation() - points[shoulder]).stableNorm();
  if (result.feasible) return d;

  if (!target.matrix().allFinite()) {
    d.cause = "non_finite";
    d.explanation = "the target pose is not finite";
  } else if (d.shoulder_distance_m > d.reach_from_shoulder_m + kReachToleranceM) {
    d.cause = "out_of_reach";
    d.explanation = "out of reach: the target is " + format("%.4g", d.shoulder_distance_m) +
                    " m from the shoulder (joint '" + d.shoulder_joint + "'), the arm reaches " +
                    format("%.3f", d.reach_from_shoulder_m) + " m from it; " +
                    result.infeasible_reason;
  } else if (!d.at_limits.empty()) {
    d.cause = "joint_limit";
    d.explanation = "joint limits: the closest solution holds " + limits_text(d.at_limits) + "; " +
                    result.infeasible_reason;
  } else {
    d.cause = "back_check";
    d.explanation = result.infeasible_reason;
  }
  return d;
}

}  // namespace gv2r::core
