#include "hardware/execution/trial_log.hpp"

#include <cstdio>

#include "core/common/log.hpp"

namespace gv2r::hw {

std::string snapshot_summary(const core::SceneBundle& observation) {
  std::string parts;
  for (const core::PartMask& part : observation.parts)
    parts += (parts.empty() ? "" : ", ") + part.name;
  std::string text = std::to_string(observation.rgb.cols) + "x" +
                     std::to_string(observation.rgb.rows) + ", parts " +
                     (parts.empty() ? "none" : parts);
  if (!observation.instruction.empty()) text += ": \"" + observation.instruction + "\"";
  return text;
}

std::string draw_label(int count, int drawn_before, int budget) {
  return std::to_string(count) + " candidate" + (count == 1 ? "" : "s") + " (" +
         std::to_string(drawn_before + 1) + "-" + std::to_string(drawn_before + count) +
         " of budget " + std::to_string(budget) + ")";
}

void log_screen_verdict(const std::string& name, const core::ScreenVerdict& verdict) {
  core::log_info("screen " + name + ": " +
                 (verdict.pass ? std::string("pass") : "rejected (" + verdict.reason + ")"));
}

std::string plan_summary(const core::Plan& plan) {
  const core::ScoredGrasp* grasp = plan.grasps.best();
  int mask_valid = 0;
  for (const auto& g : plan.grasps.scored) mask_valid += g.mask_valid ? 1 : 0;
  char text[256];
  if (!grasp) {
    std::snprintf(text, sizeof(text), "no grasp: none of %zu grasp candidates is mask-valid",
                  plan.grasps.scored.size());
    return text;
  }
  const auto& ik = plan.trajectory.ik;
  const auto& timed = plan.trajectory.smoothed.trajectory.time_s;
  std::snprintf(text, sizeof(text),
                "%s: grasp S %.2f (%d of %zu mask-valid%s), IK %d of %zu frames feasible, "
                "%.1f s of motion",
                plan.feasible ? "feasible" : "infeasible", grasp->S, mask_valid,
                plan.grasps.scored.size(), grasp->reachable ? "" : ", grasp not reachable",
                ik.feasible_count, ik.frames.size(), timed.empty() ? 0.0 : timed.back());
  std::string summary = text;
  if (!plan.trajectory.within_duration) summary += ", too long (trajectory.max_duration_s)";
  if (!plan.trajectory.smoothed.infeasible_samples.empty())
    summary += ", " + std::to_string(plan.trajectory.smoothed.infeasible_samples.size()) +
               " smoothed samples fail the FK back-check";
  return summary;
}

std::string execution_summary(const ExecutionResult& execution) {
  char text[160];
  std::snprintf(text, sizeof(text), "%zu samples, depth error %.1f mm RMS over %d measurements",
                execution.samples.size(), 1000.0 * execution.depth_error_rms_m,
                execution.measured_samples);
  if (execution.failure == core::TrialFailure::error)
    return "backend fault (" + execution.failure_detail + "), " + text;
  if (execution.failure != core::TrialFailure::none)
    return std::string(to_string(execution.failure)) + " (" + execution.failure_detail + "), " +
           text;
  return std::string(execution.completed ? "completed, " : "stopped early, ") + text;
}

}  // namespace gv2r::hw
