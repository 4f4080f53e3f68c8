#include "experiments/report/experiment_charts.hpp"

#include <algorithm>

#include "experiments/chart_colours.hpp"
#include "experiments/failure_chart.hpp"
#include "experiments/metrics.hpp"
#include "experiments/report/stacked_bar_chart.hpp"

namespace gv2r::exp {
namespace {

const char* kRateCaption =
    "Bars: success rate; error bars: 95 % Wilson score interval; labels: rate and "
    "successes/trials (n/a: no trial). Colours are fixed per method in every chart; further "
    "variants of a method are lighter shades of its colour.";

// Colour and shade of the series entry `id` (the `index`-th of its axis).
void style_series(const ExperimentDefinition& definition, TableAxis axis, const std::string& id,
                  std::size_t index, RateSeries& series) {
  const auto found = std::find_if(definition.variants.begin(), definition.variants.end(),
                                  [&](const Variant& v) { return v.name == id; });
  if (axis == TableAxis::variant && found != definition.variants.end()) {
    series.colour = method_colour(found->method);
    series.opacity = chart_fill_opacity(variant_index_within_method(
        definition, static_cast<std::size_t>(found - definition.variants.begin())));
    return;
  }
  series.colour = pooled_colour(definition);
  series.opacity = chart_fill_opacity(static_cast<int>(index));
}

TableSpec pooled_spec(TableAxis columns, bool total_column) {
  TableSpec spec;
  spec.name = "chart";
  spec.rows = TableAxis::variant;
  spec.columns = columns;
  spec.total_column = total_column;
  return spec;
}

bool has_method_task_table(const ExperimentDefinition& definition) {
  return std::any_of(definition.tables.begin(), definition.tables.end(), [](const TableSpec& t) {
    const bool variant = t.rows == TableAxis::variant || t.columns == TableAxis::variant;
    const bool task = t.rows == TableAxis::task || t.columns == TableAxis::task;
    return is_success_table(t) && variant && task;
  });
}

void add_failure_chart(const ExperimentFolder& folder, HtmlPage& page) {
  const ExperimentDefinition& definition = folder.definition;
  StackedBarChart chart;
  chart.id = "fig-failures";
  chart.title = "Trials per outcome class";
  const auto classes = failure_chart_classes(definition, folder.records);
  for (const core::TrialFailure failure : classes)
    chart.classes.push_back(
        {failure == core::TrialFailure::none ? "success" : std::string(to_string(failure)),
         failure_class_colour(failure)});
  for (const FailureBar& bar : failure_chart_bars(definition, folder.records)) {
    StackedBar stacked{bar.task_label, bar.variant_label, {}};
    for (const core::TrialFailure failure : classes) stacked.counts.push_back(bar.count(failure));
    chart.bars.push_back(std::move(stacked));
  }
  page.figure(render_stacked_bar_chart(chart),
              "Trials of each task (and variant) by outcome class (core::TrialFailure), bottom "
              "up in declaration order; n = trials recorded.");
}

}  // namespace

bool is_success_table(const TableSpec& table) {
  auto plain = [](TableAxis a) { return a != TableAxis::metric && a != TableAxis::failure; };
  const MetricInfo* metric = find_metric(table.metric);
  return plain(table.rows) && plain(table.columns) && metric &&
         metric->aggregation == Aggregation::success_rate;
}

RateBarChart rate_chart_of_table(const ExperimentDefinition& definition, const BuiltTable& table,
                                 const std::string& id, const std::string& title) {
  const bool by_columns =
      table.spec.columns == TableAxis::variant && table.spec.rows != TableAxis::variant;
  const auto& series_ids = by_columns ? table.column_ids : table.row_ids;
  const auto& series_labels = by_columns ? table.column_labels : table.row_labels;
  RateBarChart chart;
  chart.id = id;
  chart.title = title;
  chart.groups = by_columns ? table.row_labels : table.column_labels;
  for (std::size_t s = 0; s < series_ids.size(); ++s) {
    RateSeries series;
    series.label = series_labels[s];
    style_series(definition, by_columns ? table.spec.columns : table.spec.rows, series_ids[s], s,
                 series);
    for (std::size_t g = 0; g < chart.groups.size(); ++g) {
      const TableCell& cell = by_columns ? table.cells[g][s] : table.cells[s][g];
      series.bars.push_back({static_cast<int>(cell.value.count), cell.value.n, cell.value.ci_low,
                             cell.value.ci_high});
    }
    chart.series.push_back(std::move(series));
  }
  return chart;
}

void add_experiment_charts(const ExperimentFolder& folder, HtmlPage& page) {
  const ExperimentDefinition& definition = folder.definition;
  if (folder.trials.empty()) {
    page.missing("No planned trial is recorded in trials.csv yet: there is nothing to chart.");
    return;
  }
  // Per method, pooled over the tasks (and levels): the total column of a variant x task table.
  RateBarChart methods = rate_chart_of_table(
      definition, build_table(definition, pooled_spec(TableAxis::task, true), folder.records),
      "fig-success-methods", "Success rate per method (all tasks pooled)");
  methods.groups = {definition.perturb.size() > 1 ? "All tasks and levels" : "All tasks"};
  for (RateSeries& series : methods.series) series.bars = {series.bars.back()};
  page.figure(render_rate_bar_chart(methods), kRateCaption);
  for (const TableSpec& spec : definition.tables) {
    if (!is_success_table(spec)) continue;
    const BuiltTable table = build_table(definition, spec, folder.records);
    page.figure(render_rate_bar_chart(rate_chart_of_table(
                    definition, table, "fig-success-" + spec.name,
                    "Success rate: " + (spec.caption.empty() ? spec.name : spec.caption))),
                std::string("Table ") + spec.name + ". " + kRateCaption);
  }
  if (definition.tasks.size() > 1 && !has_method_task_table(definition)) {
    const BuiltTable table =
        build_table(definition, pooled_spec(TableAxis::task, false), folder.records);
    page.figure(render_rate_bar_chart(rate_chart_of_table(definition, table, "fig-success-tasks",
                                                          "Success rate per method and task")),
                kRateCaption);
  }
  add_failure_chart(folder, page);
}

}  // namespace gv2r::exp
