#include "experiments/report/experiment_folder.hpp"

#include "core/common/error.hpp"
#include "experiments/tables_output.hpp"
#include "experiments/trial_plan.hpp"

namespace gv2r::exp {
namespace fs = std::filesystem;

bool is_experiment_folder(const fs::path& dir) {
  return fs::is_regular_file(dir / "definition.yaml") || fs::is_regular_file(dir / "trials.csv");
}

TrialFolderState trial_folder_state(const fs::path& folder) {
  if (!fs::is_directory(folder)) return TrialFolderState::missing;
  if (!fs::is_regular_file(folder / "trial.json")) return TrialFolderState::no_record;
  return fs::is_regular_file(folder / "report.html") ? TrialFolderState::report
                                                     : TrialFolderState::record;
}

ExperimentFolder read_experiment_folder(const fs::path& dir, std::ostream& log) {
  ExperimentFolder folder;
  folder.dir = dir;
  const fs::path definition = dir / "definition.yaml";
  core::require_input(fs::is_regular_file(definition),
                      definition.string() +
                          ": missing (an experiment folder holds trials.csv and definition.yaml)");
  folder.definition = read_definition_file(definition, DefinitionChecks{nullptr, false});
  const fs::path csv = dir / "trials.csv";
  folder.has_trials_csv = fs::is_regular_file(csv);
  if (folder.has_trials_csv) folder.records = read_experiment_trials(csv, log);
  for (const TrialRecord& record : folder.records) {
    if (!is_planned(folder.definition, record.id())) {
      ++folder.unplanned_records;
      continue;
    }
    ExperimentTrial trial;
    trial.record = &record;
    trial.folder = fs::path("trials") / record.variant / record.id().trial_key();
    trial.state = trial_folder_state(dir / trial.folder);
    folder.trials.push_back(trial);
  }
  for (const Variant& variant : folder.definition.variants) {
    const fs::path config = fs::path("config") / (variant.name + ".yaml");
    if (fs::is_regular_file(dir / config)) folder.configs.push_back(config);
  }
  return folder;
}

}  // namespace gv2r::exp
