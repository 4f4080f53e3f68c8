#pragma once
// What an experiment output folder (the output of `genvid2robot experiment`, runner.hpp) holds,
// read for the experiment report: the resolved definition, the trial records of trials.csv, the
// variants' resolved configurations and, per recorded trial, what its own folder
// trials/<variant>/<trial_key>/ holds.

#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "experiments/definition.hpp"
#include "experiments/trial.hpp"

namespace gv2r::exp {

/// What a recorded trial's own folder holds.
enum class TrialFolderState {
  report,     ///< report.html (and its trial.json)
  record,     ///< trial.json but no report.html yet
  no_record,  ///< the folder without trial.json (e.g. a dry run's log.txt only)
  missing,    ///< no folder (e.g. a trial taken from another run, or a merged shard)
};

struct ExperimentTrial {
  const TrialRecord* record = nullptr;
  std::filesystem::path folder;  ///< relative to the experiment folder
  TrialFolderState state = TrialFolderState::missing;
};

struct ExperimentFolder {
  ExperimentFolder() = default;
  ExperimentFolder(ExperimentFolder&&) = default;  // (trials point into records)
  ExperimentFolder(const ExperimentFolder&) = delete;
  ExperimentFolder& operator=(const ExperimentFolder&) = delete;

  std::filesystem::path dir;
  ExperimentDefinition definition;
  bool has_trials_csv = false;
  std::vector<TrialRecord> records;     ///< every row of trials.csv, each trial once
  std::vector<ExperimentTrial> trials;  ///< the records of planned trials, in file order
  int unplanned_records = 0;            ///< rows of trials the definition does not plan (ignored)
  /// Resolved variant configurations present, relative: "config/<variant>.yaml".
  std::vector<std::filesystem::path> configs;
};

/// Whether `dir` looks like an experiment output folder: it holds definition.yaml or trials.csv.
bool is_experiment_folder(const std::filesystem::path& dir);

/// Reads `dir` (warnings about trials.csv go to `log`). A missing trials.csv means no trial
/// yet. Throws core::InputError when definition.yaml is missing or invalid or trials.csv is
/// malformed.
ExperimentFolder read_experiment_folder(const std::filesystem::path& dir, std::ostream& log);

/// The trial folder's state, looked up again (after trial reports were written).
TrialFolderState trial_folder_state(const std::filesystem::path& folder);

}  // namespace gv2r::exp
