#pragma once
// The trials a definition asks for, in a fixed order, and sorting records into that order.

#include <vector>

#include "experiments/definition.hpp"
#include "experiments/trial.hpp"
#include "experiments/trial_identity.hpp"

namespace gv2r::exp {

struct PlannedTrial {
  TrialId id;
  std::string method;
  std::uint64_t seed = 0;
  std::string trial_key;
  int key_number = 0;  // position of trial_key among the definition's keys (shards use it)
};

/// Every trial of `definition` in `shard`, key-major (task, perturb, trial index in definition
/// order), then variant: the variants of one trial are adjacent, so its shared folder is
/// generated once and can be dropped soon after.
std::vector<PlannedTrial> plan_trials(const ExperimentDefinition& definition,
                                      const Shard& shard = {});

/// True when `id` is a trial of `definition` (known variant, task and level, index in range).
bool is_planned(const ExperimentDefinition& definition, const TrialId& id);

/// Sorts records deterministically: by variant, task and perturbation level in definition
/// order, then trial index; records outside the definition go last, by their names.
void sort_in_definition_order(const ExperimentDefinition& definition,
                              std::vector<TrialRecord>& records);

}  // namespace gv2r::exp
