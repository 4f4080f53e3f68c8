#pragma once
// The outcome class of one trial: the one list of the values trial.json "failure" and
// trials.csv "failure" hold (docs/architecture.md "Names"). The trial runner
// (hardware/execution), the executor and the experiments all use this type; the names are
// written only through to_string and read only through parse_trial_failure.

#include <span>
#include <string>
#include <string_view>

namespace gv2r::core {

/// Declaration order is the order of tables and charts. `error` stays last:
/// all_trial_failures() counts up to it.
enum class TrialFailure {
  none,                   ///< success (trial.json "failure": null, trials.csv "none")
  no_accepted_candidate,  ///< no generated candidate passed verification within the budget
  keypoint_loss,          ///< too few valid 2D-3D correspondences for stable PnP
  workspace_limit,        ///< induced TCP trajectory unreachable / IK infeasible
  grasp_failure,          ///< grasp not achieved or object lost
  task_not_achieved,      ///< executed, but the task check failed
  not_run,                ///< dry run: nothing was executed
  error,                  ///< a backend fault during execution, or the trial threw
};

/// The snake_case name written to trial.json and trials.csv ("workspace_limit").
std::string_view to_string(TrialFailure failure);
/// Inverse of to_string. Throws InputError "<where>: unknown failure class '<text>' (known:
/// none, no_accepted_candidate, ...)" for any other text.
TrialFailure parse_trial_failure(std::string_view text, const std::string& where);
/// Every value in declaration order (none first, error last).
std::span<const TrialFailure> all_trial_failures();

}  // namespace gv2r::core
