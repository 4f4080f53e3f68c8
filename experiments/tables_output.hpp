#pragma once
// Writes all tables of an experiment from its trial records: for each table of the definition
// <name>.md, <name>.csv and <name>.tex, plus tables.md (all Markdown tables in one file) and
// the success-rate chart. Everything here is regenerated from trials.csv alone.

#include <filesystem>
#include <ostream>
#include <vector>

#include "experiments/definition.hpp"
#include "experiments/success_chart.hpp"
#include "experiments/trial.hpp"

namespace gv2r::exp {

/// Writes the tables into `dir` (created). Returns the files written.
std::vector<std::filesystem::path> write_tables(const std::filesystem::path& dir,
                                                const ExperimentDefinition& definition,
                                                const std::vector<TrialRecord>& records,
                                                const ChartOptions& chart, std::ostream& log);

/// The records of an experiment's trials.csv (a missing file: none), each trial once: a torn last
/// row is dropped and a repeated row with the same result counted once, each with a warning in
/// `log`. Throws core::InputError on a malformed file or rows of one trial that disagree.
std::vector<TrialRecord> read_experiment_trials(const std::filesystem::path& csv_path,
                                                std::ostream& log);

/// `genvid2robot tables DIR`: reads DIR/trials.csv and DIR/definition.yaml (or
/// `definition_file` when not empty, e.g. to tabulate a finished run with another layout) and
/// writes the tables into DIR. Throws core::InputError when DIR has no trials.csv or the
/// definition is invalid.
std::vector<std::filesystem::path> regenerate_tables(const std::filesystem::path& dir,
                                                     const std::filesystem::path& definition_file,
                                                     const ChartOptions& chart, std::ostream& log);

}  // namespace gv2r::exp
