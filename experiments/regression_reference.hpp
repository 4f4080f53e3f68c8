#pragma once
// The regression gate: an experiment's results compared with a committed reference
// (`genvid2robot experiment DEF --reference FILE`; `--update-reference` writes FILE).
//  - Per trial (variant, task, perturb, trial index and seed): the outcome, success or its
//    failure class, must be the reference's.
//  - Per variant and statistic (kReferenceStatistics, the columns of trials.csv): the mean
//    over the trials that measured it must stay within three standard errors of the
//    reference mean, the standard error being the spread of the reference's own trials
//    (their standard deviation over the seeds / sqrt(n)); where those trials agree exactly,
//    within a relative 1e-6. The number of trials that measured it must be the reference's.
// A trial the reference does not have, or one it has that did not run, is a difference too.
//
// Reference file (JSON): {"experiment", "commit", "trials": [{"variant", "task", "perturb",
// "trial", "seed", "outcome"}], "statistics": {variant: {statistic: {"mean", "std", "n"}}}}.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "experiments/trial.hpp"

namespace gv2r::exp {

/// The trials.csv columns the gate compares.
const std::vector<std::string>& reference_statistics();

/// The reference of `records` (one experiment's trials).
nlohmann::json make_reference(const std::string& experiment,
                              const std::vector<TrialRecord>& records);

/// Every difference between `records` and `reference`, one line each naming the trial or the
/// variant and statistic ("genvid2robot/lifting/fixed/1 (seed 1001): outcome grasp_failure,
/// reference success"); empty when they agree. Throws core::InputError for a malformed
/// reference.
std::vector<std::string> compare_with_reference(const nlohmann::json& reference,
                                                const std::vector<TrialRecord>& records);

}  // namespace gv2r::exp
