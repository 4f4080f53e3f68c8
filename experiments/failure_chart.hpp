#pragma once
// The failure-analysis chart (failure_classes.png): one stacked bar per task (per variant and
// task when there are several variants) whose segments count the trials of each outcome class
// (success and the failure classes of core/pipeline/trial_failure.hpp, each in its fixed colour),
// labelled with the number of trials n. Drawn for a definition that tabulates failure classes (a
// table with rows or columns `failure`); the success-rate chart only when some other table is there
// (a failure analysis gets its failure chart, not success rates).

#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "experiments/definition.hpp"
#include "experiments/success_chart.hpp"
#include "experiments/trial.hpp"

namespace gv2r::exp {

/// Whether some table of the definition tabulates failure classes.
bool wants_failure_chart(const ExperimentDefinition& definition);
/// Whether some table does not (it has success rates or other metrics to chart).
bool wants_success_chart(const ExperimentDefinition& definition);

/// One bar of the failure chart: the planned trials of one task (of one variant when the
/// definition has several).
struct FailureBar {
  std::string label;  ///< "<task>" or "<task> / <variant>"
  std::string task_label;
  std::string variant_label;  ///< empty when the definition has one variant
  std::vector<const TrialRecord*> trials;
  /// How many of the trials ended in `failure` (none: succeeded).
  int count(core::TrialFailure failure) const;
};
/// The bars in definition order (variants, then tasks); they point into `records`.
std::vector<FailureBar> failure_chart_bars(const ExperimentDefinition& definition,
                                           const std::vector<TrialRecord>& records);

/// One line per bar: "label", then the count of each class of failure_chart_classes(), then n.
std::string failure_chart_data(const ExperimentDefinition& definition,
                               const std::vector<TrialRecord>& records);
/// The classes shown: success, then every failure class some trial has, in declaration order.
std::vector<core::TrialFailure> failure_chart_classes(const ExperimentDefinition& definition,
                                                      const std::vector<TrialRecord>& records);
std::string failure_chart_script(const ExperimentDefinition& definition,
                                 const std::vector<TrialRecord>& records,
                                 const std::filesystem::path& data_file,
                                 const std::filesystem::path& png_file,
                                 const ChartOptions& options);

/// Writes failure_classes.{dat,gp} into `dir` and runs gnuplot to draw failure_classes.png
/// (true when drawn; a missing or failing gnuplot is a warning in `log`).
bool write_failure_chart(const std::filesystem::path& dir, const ExperimentDefinition& definition,
                         const std::vector<TrialRecord>& records, const ChartOptions& options,
                         std::ostream& log);

}  // namespace gv2r::exp
