#pragma once
// The outcome class of one trial (docs/architecture.md trial.json "failure"), plus two classes that
// only experiments use: `not_run` (a dry-run method that runs nothing) and `error` (the trial
// function threw; its message is kept in the record).

#include <string>
#include <string_view>
#include <vector>

namespace gv2r::exp {

enum class FailureClass {
  none,                   // success
  no_accepted_candidate,  // no generated candidate passed verification within the budget
  keypoint_loss,          // too few valid 2D-3D correspondences for stable PnP
  workspace_limit,        // induced TCP trajectory unreachable / IK infeasible
  grasp_failure,          // grasp not achieved or object lost
  task_not_achieved,      // executed, but the task check failed
  not_run,                // dry-run method: nothing was executed
  error,                  // the trial function threw (see TrialRecord::error)
};

/// The snake_case name used in trials.csv and tables ("workspace_limit").
std::string_view to_string(FailureClass failure);
/// Parses a name written by to_string. Throws core::InputError "<where>: unknown failure
/// class '<text>'" otherwise.
FailureClass parse_failure_class(std::string_view text, const std::string& where);
/// Every class in declaration order (none first).
const std::vector<FailureClass>& all_failure_classes();

}  // namespace gv2r::exp
