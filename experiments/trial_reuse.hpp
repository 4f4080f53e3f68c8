#pragma once
// Taking finished trials from other runs instead of running them again (`experiment --reuse
// DIR`): definitions that share trials -- the same variant on the same seeds, e.g. the fixed
// level of layout_perturbation and GenVid2Robot in main_comparison -- run them once.
//
// A trial of this run is taken from DIR when DIR/trials.csv has a row of the same identity
// (variant name, task, level, trial index), seed and method, recorded without an error, and
// DIR/config/<variant>.yaml equals this run's resolved configuration of that variant (but for
// the runner's own `experiments` section). The runs are deterministic, so such a row is what
// running the trial again would give; a DIR made with another configuration gives nothing.

#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "experiments/trial.hpp"
#include "experiments/trial_plan.hpp"

namespace gv2r::exp {

struct ReusedTrials {
  std::vector<TrialRecord> records;  // in plan order
  /// Per reuse folder, how many of its rows were taken (for the log).
  std::vector<std::pair<std::filesystem::path, int>> taken_per_dir;
};

/// The trials of `plan` not in `done` that the folders `dirs` (searched in order) hold.
/// `variant_configs`: the resolved configuration of each variant of this run (YAML text).
/// Throws core::InputError "--reuse DIR: ..." when a folder has no trials.csv.
ReusedTrials find_reusable_trials(const std::vector<std::filesystem::path>& dirs,
                                  const std::vector<PlannedTrial>& plan,
                                  const std::map<std::string, std::string>& variant_configs,
                                  const std::set<TrialId>& done);

}  // namespace gv2r::exp
