#include "experiments/table_builder.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "experiments/trial_plan.hpp"

namespace gv2r::exp {
namespace {

// Whether a record belongs to the entry `id` of `axis` (metric axes do not filter).
bool matches(const TrialRecord& record, TableAxis axis, const std::string& id) {
  if (id == kTotalId) return true;
  switch (axis) {
    case TableAxis::variant:
      return record.variant == id;
    case TableAxis::task:
      return record.task == id;
    case TableAxis::perturb:
      return record.perturb == id;
    case TableAxis::metric:
      return true;
    case TableAxis::failure:
      return id == "success" ? record.success : to_string(record.failure) == id;
  }
  return false;
}

bool is_optional_failure(const std::string& id) {
  return id == to_string(core::TrialFailure::not_run) || id == to_string(core::TrialFailure::error);
}

std::vector<std::string> entries_with_total(const ExperimentDefinition& definition,
                                            const TableSpec& table, TableAxis axis, bool total,
                                            const std::vector<const TrialRecord*>& used) {
  auto ids = axis_entries(definition, table, axis);
  if (axis == TableAxis::failure) {
    ids.erase(std::remove_if(ids.begin(), ids.end(),
                             [&](const std::string& id) {
                               return is_optional_failure(id) &&
                                      std::none_of(used.begin(), used.end(), [&](const auto* r) {
                                        return matches(*r, axis, id);
                                      });
                             }),
              ids.end());
  }
  if (total) ids.push_back(kTotalId);
  return ids;
}

void mark_best(std::vector<TableCell*> group) {
  double best = std::numeric_limits<double>::quiet_NaN();
  for (const TableCell* cell : group) {
    if (!cell->metric || !cell->value.has_value) continue;
    const double v = cell->value.value;
    if (std::isnan(best) || (cell->metric->higher_is_better ? v > best : v < best)) best = v;
  }
  if (std::isnan(best)) return;
  // When every measured cell ties there is no best one.
  const bool all_tie = std::all_of(group.begin(), group.end(), [&](const TableCell* cell) {
    return !cell->metric || !cell->value.has_value || cell->value.value == best;
  });
  if (all_tie && group.size() > 1) return;
  for (TableCell* cell : group)
    if (cell->metric && cell->value.has_value && cell->value.value == best) cell->bold = true;
}

}  // namespace

std::string row_header(TableAxis rows) {
  switch (rows) {
    case TableAxis::variant:
      return "Method";
    case TableAxis::task:
      return "Task";
    case TableAxis::perturb:
      return "Layout";
    case TableAxis::metric:
      return "Metric";
    case TableAxis::failure:
      return "Outcome";
  }
  return "";
}

BuiltTable build_table(const ExperimentDefinition& definition, const TableSpec& table,
                       const std::vector<TrialRecord>& records) {
  BuiltTable built;
  built.spec = table;
  built.trials_planned = definition.planned_trial_count();
  std::vector<const TrialRecord*> used;
  for (const auto& record : records)
    if (is_planned(definition, record.id())) used.push_back(&record);
  built.trials_used = static_cast<int>(used.size());

  built.row_ids = entries_with_total(definition, table, table.rows, table.total_row, used);
  built.column_ids = entries_with_total(definition, table, table.columns, table.total_column, used);
  for (const auto& id : built.row_ids)
    built.row_labels.push_back(axis_entry_label(definition, table, table.rows, id));
  for (const auto& id : built.column_ids)
    built.column_labels.push_back(axis_entry_label(definition, table, table.columns, id));

  const bool failure_axis = table.rows == TableAxis::failure || table.columns == TableAxis::failure;
  for (const auto& row_id : built.row_ids) {
    std::vector<TableCell> row;
    for (const auto& column_id : built.column_ids) {
      std::vector<const TrialRecord*> selected;
      for (const auto* record : used) {
        // A failure axis' total pools all outcomes of the other axis' entry.
        if (matches(*record, table.rows, row_id) && matches(*record, table.columns, column_id))
          selected.push_back(record);
      }
      TableCell cell;
      if (failure_axis) {
        const TableAxis other = table.rows == TableAxis::failure ? table.columns : table.rows;
        const std::string& other_id = table.rows == TableAxis::failure ? column_id : row_id;
        int all = 0;
        for (const auto* record : used) all += matches(*record, other, other_id) ? 1 : 0;
        cell.value.n = all;
        cell.value.count = static_cast<double>(selected.size());
        cell.value.has_value = all > 0;
        cell.value.value = all > 0 ? cell.value.count / all : kNotMeasured;
      } else {
        std::string metric_id = table.metric;
        if (table.rows == TableAxis::metric) metric_id = row_id;
        if (table.columns == TableAxis::metric) metric_id = column_id;
        cell.metric = find_metric(metric_id);
        cell.value = aggregate_metric(*cell.metric, selected);
      }
      row.push_back(cell);
    }
    built.cells.push_back(std::move(row));
  }

  if (table.bold_best && !failure_axis) {
    const std::size_t rows = built.row_ids.size();
    const std::size_t columns = built.column_ids.size();
    auto is_total_row = [&](std::size_t r) { return built.row_ids[r] == kTotalId; };
    auto is_total_column = [&](std::size_t c) { return built.column_ids[c] == kTotalId; };
    if (table.rows == TableAxis::metric) {
      for (std::size_t r = 0; r < rows; ++r) {
        std::vector<TableCell*> group;
        for (std::size_t c = 0; c < columns; ++c)
          if (!is_total_column(c)) group.push_back(&built.cells[r][c]);
        mark_best(group);
      }
    } else {
      for (std::size_t c = 0; c < columns; ++c) {
        std::vector<TableCell*> group;
        for (std::size_t r = 0; r < rows; ++r)
          if (!is_total_row(r)) group.push_back(&built.cells[r][c]);
        mark_best(group);
      }
    }
  }
  return built;
}

}  // namespace gv2r::exp
