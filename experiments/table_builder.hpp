#pragma once
// Builds a table of an experiment (rows x columns of aggregated cells) from trial records
// alone, following the definition's TableSpec.

#include <string>
#include <vector>

#include "experiments/definition.hpp"
#include "experiments/metrics.hpp"
#include "experiments/trial.hpp"

namespace gv2r::exp {

struct TableCell {
  MetricValue value;
  /// The metric of the cell; nullptr for a failure-count cell (value.count of value.n trials).
  const MetricInfo* metric = nullptr;
  bool bold = false;  // best of its column (or row), when the table asks for it
};

struct BuiltTable {
  TableSpec spec;
  std::vector<std::string> row_ids;  // ids along the rows, "all" last for a total row
  std::vector<std::string> column_ids;
  std::vector<std::string> row_labels;
  std::vector<std::string> column_labels;
  std::vector<std::vector<TableCell>> cells;  // [row][column]
  int trials_used = 0;                        // records of planned trials that fed the table
  int trials_planned = 0;                     // trials the definition plans
};

/// Aggregates `records` (records of trials the definition does not plan are ignored). Rows
/// and columns for the failure classes `not_run` and `error` appear only when such trials
/// exist.
BuiltTable build_table(const ExperimentDefinition& definition, const TableSpec& table,
                       const std::vector<TrialRecord>& records);

/// Header of the row-label column: "Method", "Task", "Layout", "Metric" or "Outcome".
std::string row_header(TableAxis rows);

}  // namespace gv2r::exp
