#include "experiments/trial_plan.hpp"

#include <algorithm>
#include <tuple>

namespace gv2r::exp {
namespace {

int position(const std::vector<std::string>& list, const std::string& value) {
  const auto it = std::find(list.begin(), list.end(), value);
  return it == list.end() ? static_cast<int>(list.size()) : static_cast<int>(it - list.begin());
}

}  // namespace

std::vector<PlannedTrial> plan_trials(const ExperimentDefinition& definition, const Shard& shard) {
  std::vector<PlannedTrial> plan;
  int key_number = 0;
  for (const auto& task : definition.tasks) {
    for (const auto& perturb : definition.perturb) {
      for (int index = 0; index < definition.trials_per_task; ++index, ++key_number) {
        if (!shard.contains_key_number(key_number)) continue;
        for (const auto& variant : definition.variants) {
          PlannedTrial trial;
          trial.id = {variant.name, task, perturb, index};
          trial.method = variant.method;
          trial.seed = derive_trial_seed(definition.base_seed, task, index);
          trial.trial_key = make_trial_key(task, perturb, index);
          trial.key_number = key_number;
          plan.push_back(std::move(trial));
        }
      }
    }
  }
  return plan;
}

bool is_planned(const ExperimentDefinition& definition, const TrialId& id) {
  std::vector<std::string> variants;
  for (const auto& variant : definition.variants) variants.push_back(variant.name);
  return position(variants, id.variant) < static_cast<int>(variants.size()) &&
         position(definition.tasks, id.task) < static_cast<int>(definition.tasks.size()) &&
         position(definition.perturb, id.perturb) < static_cast<int>(definition.perturb.size()) &&
         id.trial_index >= 0 && id.trial_index < definition.trials_per_task;
}

void sort_in_definition_order(const ExperimentDefinition& definition,
                              std::vector<TrialRecord>& records) {
  std::vector<std::string> variants;
  for (const auto& variant : definition.variants) variants.push_back(variant.name);
  auto key = [&](const TrialRecord& r) {
    return std::make_tuple(position(variants, r.variant), r.variant,
                           position(definition.tasks, r.task), r.task,
                           position(definition.perturb, r.perturb), r.perturb, r.trial_index);
  };
  std::stable_sort(records.begin(), records.end(),
                   [&](const TrialRecord& a, const TrialRecord& b) { return key(a) < key(b); });
}

}  // namespace gv2r::exp
