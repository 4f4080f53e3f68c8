#include "hardware/realman/safety_guard.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/common/error.hpp"

namespace gv2r::hw::realman {
namespace {

std::string fixed(double value, int digits = 4) {
  char text[64];
  std::snprintf(text, sizeof(text), "%.*f", digits, value);
  return text;
}

std::string vec3(const Eigen::Vector3d& v) {
  char text[96];
  std::snprintf(text, sizeof(text), "(%.3f, %.3f, %.3f)", v.x(), v.y(), v.z());
  return text;
}

void prefix_all(std::vector<std::string>& problems, const std::string& prefix,
                std::vector<std::string> found) {
  for (auto& p : found) problems.push_back(prefix + p);
}

}  // namespace

bool WorkspaceBox::contains(const Eigen::Vector3d& p_base) const {
  return (p_base.array() >= min_m.array()).all() && (p_base.array() <= max_m.array()).all();
}

std::string PlanCheck::summary(std::size_t max_listed) const {
  if (problems.empty()) return "plan within limits";
  std::string line;
  for (std::size_t i = 0; i < problems.size() && i < max_listed; ++i)
    line += (i ? "; " : "") + problems[i];
  if (problems.size() > max_listed)
    line += "; and " + std::to_string(problems.size() - max_listed) + " more";
  return line;
}

SafetyGuard::SafetyGuard(SafetyLimits limits) : limits_(std::move(limits)) {
  const JointLimits& j = limits_.joints;
  const auto n = static_cast<Eigen::Index>(j.names.size());
  core::require_input(n > 0, "safety limits: no joints");
  core::require_input(
      j.lower_rad.size() == n && j.upper_rad.size() == n && j.velocity_rad_s.size() == n,
      "safety limits: joint limit vectors differ in size");
  core::require_input(limits_.joint_limit_margin_rad >= 0.0,
                      "realman.joint_limit_margin_rad: must be >= 0");
  for (Eigen::Index i = 0; i < n; ++i)
    core::require_input(j.upper_rad[i] - j.lower_rad[i] > 2.0 * limits_.joint_limit_margin_rad,
                        "realman.joint_limit_margin_rad: leaves no range for " +
                            j.names[static_cast<std::size_t>(i)]);
  core::require_input(
      limits_.max_step_rad > 0.0 && limits_.max_step_rad <= kControllerStepLimitRad + 1e-12,
      "realman.max_step_rad: must be in (0, 10 deg = 0.1745 rad]");
  core::require_input(
      std::isfinite(limits_.max_joint_speed_rad_s) && limits_.max_joint_speed_rad_s > 0.0,
      "realman.max_joint_speed_rad_s: must be > 0");
  core::require_input(
      limits_.workspace_base.min_m.allFinite() && limits_.workspace_base.max_m.allFinite() &&
          (limits_.workspace_base.min_m.array() < limits_.workspace_base.max_m.array()).all(),
      "realman.workspace: min_m must be below max_m on every axis");
  core::require_input(limits_.path_sample_step_rad > 0.0,
                      "safety limits: path_sample_step_rad must be > 0");
}

double SafetyGuard::step_cap_rad(double period_s) const {
  const double speed_cap =
      std::min(limits_.max_joint_speed_rad_s, limits_.joints.velocity_rad_s.minCoeff());
  return std::min(limits_.max_step_rad, speed_cap * period_s);
}

std::vector<std::string> SafetyGuard::configuration_problems(
    const Eigen::VectorXd& joint_rad) const {
  std::vector<std::string> problems;
  const JointLimits& j = limits_.joints;
  if (joint_rad.size() != j.dof()) {
    problems.push_back("has " + std::to_string(joint_rad.size()) + " joints, the arm has " +
                       std::to_string(j.dof()));
    return problems;
  }
  if (!joint_rad.allFinite()) {
    problems.push_back("joint values not finite");
    return problems;
  }
  const double margin = limits_.joint_limit_margin_rad;
  for (Eigen::Index i = 0; i < joint_rad.size(); ++i) {
    const double lo = j.lower_rad[i] + margin, hi = j.upper_rad[i] - margin;
    if (joint_rad[i] < lo || joint_rad[i] > hi)
      problems.push_back(j.names[static_cast<std::size_t>(i)] + " = " + fixed(joint_rad[i]) +
                         " rad outside [" + fixed(lo) + ", " + fixed(hi) +
                         "] (URDF limit less margin " + fixed(margin, 3) + ")");
  }
  if (limits_.fk_base_tcp && problems.empty()) {
    const Eigen::Vector3d p_base_tcp = limits_.fk_base_tcp(joint_rad).translation();
    if (!limits_.workspace_base.contains(p_base_tcp))
      problems.push_back("TCP at " + vec3(p_base_tcp) + " m outside the workspace box " +
                         vec3(limits_.workspace_base.min_m) + " .. " +
                         vec3(limits_.workspace_base.max_m) + " m (base frame)");
  }
  return problems;
}

std::vector<std::string> SafetyGuard::step_problems(const Eigen::VectorXd& from_rad,
                                                    const Eigen::VectorXd& to_rad,
                                                    double period_s) const {
  std::vector<std::string> problems;
  if (from_rad.size() != to_rad.size() || to_rad.size() != dof()) {
    problems.push_back("step between configurations of different sizes");
    return problems;
  }
  const double cap = step_cap_rad(period_s);
  for (Eigen::Index i = 0; i < to_rad.size(); ++i) {
    const double step = std::abs(to_rad[i] - from_rad[i]);
    if (!(step <= cap))
      problems.push_back(limits_.joints.names[static_cast<std::size_t>(i)] + " moves " +
                         fixed(step) + " rad in one " + fixed(period_s, 3) + " s period, cap " +
                         fixed(cap) + " rad (speed cap " + fixed(limits_.max_joint_speed_rad_s, 3) +
                         " rad/s, step cap " + fixed(limits_.max_step_rad) + " rad)");
  }
  return problems;
}

std::vector<std::string> SafetyGuard::joint_move_problems(const Eigen::VectorXd& from_rad,
                                                          const Eigen::VectorXd& to_rad) const {
  std::vector<std::string> problems = configuration_problems(to_rad);
  if (!problems.empty() || from_rad.size() != to_rad.size() || !from_rad.allFinite())
    return problems;
  // Intermediate configurations stay inside the joint limits when both ends do (a box is
  // convex), so only the workspace needs the samples.
  if (!limits_.fk_base_tcp) return problems;
  const double largest = (to_rad - from_rad).cwiseAbs().maxCoeff();
  const int samples =
      std::max(1, static_cast<int>(std::ceil(largest / limits_.path_sample_step_rad)));
  for (int k = 1; k < samples; ++k) {
    const double s = static_cast<double>(k) / samples;
    const Eigen::VectorXd q = from_rad + s * (to_rad - from_rad);
    const auto found = configuration_problems(q);
    if (!found.empty()) {
      problems.push_back("on the way at " + fixed(100.0 * s, 0) + "%: " + found.front());
      break;
    }
  }
  return problems;
}

PlanCheck SafetyGuard::validate_plan(const std::vector<Eigen::VectorXd>& plan_rad, double period_s,
                                     const Eigen::VectorXd* start_rad) const {
  PlanCheck check;
  if (plan_rad.empty()) {
    check.problems.push_back("plan is empty");
    return check;
  }
  if (!(period_s > 0.0)) {
    check.problems.push_back("stream period must be > 0");
    return check;
  }
  if (start_rad != nullptr)
    prefix_all(check.problems,
               "approach to point 0: ", joint_move_problems(*start_rad, plan_rad[0]));
  for (std::size_t k = 0; k < plan_rad.size(); ++k) {
    prefix_all(check.problems, "point " + std::to_string(k) + ": ",
               configuration_problems(plan_rad[k]));
    if (k > 0 && plan_rad[k].size() == dof() && plan_rad[k - 1].size() == dof())
      prefix_all(check.problems, "step " + std::to_string(k - 1) + "->" + std::to_string(k) + ": ",
                 step_problems(plan_rad[k - 1], plan_rad[k], period_s));
  }
  return check;
}

}  // namespace gv2r::hw::realman
