#include "experiments/trial_reuse.hpp"

#include "core/common/error.hpp"
#include "experiments/definition.hpp"
#include "experiments/merge.hpp"
#include "experiments/text_file.hpp"
#include "experiments/trials_csv.hpp"

namespace gv2r::exp {
namespace fs = std::filesystem;

ReusedTrials find_reusable_trials(const std::vector<fs::path>& dirs,
                                  const std::vector<PlannedTrial>& plan,
                                  const std::map<std::string, std::string>& variant_configs,
                                  const std::set<TrialId>& done) {
  ReusedTrials reused;
  std::set<TrialId> taken = done;
  for (const fs::path& dir : dirs) {
    const fs::path csv_path = dir / "trials.csv";
    core::require_input(fs::exists(csv_path),
                        "--reuse " + dir.string() + ": no trials.csv in that folder");
    TrialsCsv csv = read_trials_csv(csv_path);
    const std::vector<TrialRecord> records =
        combine_trial_records({{csv_path.string(), std::move(csv.records)}});
    std::map<TrialId, const TrialRecord*> by_id;
    for (const auto& record : records)
      if (record.failure != core::TrialFailure::error) by_id[record.id()] = &record;
    // Which variants that run resolved to the same configuration as this one.
    std::map<std::string, bool> same_config;
    for (const auto& [name, text] : variant_configs) {
      const fs::path path = dir / "config" / (name + ".yaml");
      same_config[name] = fs::exists(path) && comparable_variant_config(read_text(path)) ==
                                                  comparable_variant_config(text);
    }
    int count = 0;
    for (const PlannedTrial& trial : plan) {
      if (taken.count(trial.id)) continue;
      const auto found = by_id.find(trial.id);
      if (found == by_id.end() || !same_config[trial.id.variant]) continue;
      const TrialRecord& record = *found->second;
      if (record.seed != trial.seed || record.method != trial.method) continue;
      reused.records.push_back(record);
      taken.insert(trial.id);
      ++count;
    }
    reused.taken_per_dir.emplace_back(dir, count);
  }
  return reused;
}

}  // namespace gv2r::exp
