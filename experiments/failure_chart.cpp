#include "experiments/failure_chart.hpp"

#include <algorithm>
#include <fstream>

#include "experiments/chart_colours.hpp"
#include "experiments/gnuplot_runner.hpp"
#include "experiments/trial_plan.hpp"

namespace gv2r::exp {
int FailureBar::count(core::TrialFailure failure) const {
  return static_cast<int>(std::count_if(
      trials.begin(), trials.end(), [&](const TrialRecord* r) { return r->failure == failure; }));
}

std::vector<FailureBar> failure_chart_bars(const ExperimentDefinition& definition,
                                           const std::vector<TrialRecord>& records) {
  std::vector<FailureBar> out;
  const bool per_variant = definition.variants.size() > 1;
  for (const auto& variant : definition.variants)
    for (const auto& task : definition.tasks) {
      FailureBar bar;
      bar.task_label = axis_entry_label(definition, TableSpec{}, TableAxis::task, task);
      if (per_variant) bar.variant_label = variant.display_label();
      bar.label = bar.task_label + (per_variant ? " / " + bar.variant_label : "");
      for (const auto& record : records)
        if (record.variant == variant.name && record.task == task &&
            is_planned(definition, record.id()))
          bar.trials.push_back(&record);
      out.push_back(std::move(bar));
    }
  return out;
}

bool wants_failure_chart(const ExperimentDefinition& definition) {
  return std::any_of(definition.tables.begin(), definition.tables.end(), [](const TableSpec& t) {
    return t.rows == TableAxis::failure || t.columns == TableAxis::failure;
  });
}

bool wants_success_chart(const ExperimentDefinition& definition) {
  return definition.tables.empty() ||
         std::any_of(definition.tables.begin(), definition.tables.end(), [](const TableSpec& t) {
           return t.rows != TableAxis::failure && t.columns != TableAxis::failure;
         });
}

std::vector<core::TrialFailure> failure_chart_classes(const ExperimentDefinition& definition,
                                                      const std::vector<TrialRecord>& records) {
  std::vector<core::TrialFailure> classes{core::TrialFailure::none};
  for (const core::TrialFailure failure : core::all_trial_failures()) {
    if (failure == core::TrialFailure::none) continue;
    for (const FailureBar& bar : failure_chart_bars(definition, records))
      if (bar.count(failure) > 0) {
        classes.push_back(failure);
        break;
      }
  }
  return classes;
}

std::string failure_chart_data(const ExperimentDefinition& definition,
                               const std::vector<TrialRecord>& records) {
  const std::vector<core::TrialFailure> classes = failure_chart_classes(definition, records);
  std::string data = "# bar";
  // (data += ' ' then the number, not " " + ...: GCC 12 warns falsely, -Wrestrict)
  for (const core::TrialFailure failure : classes) {
    data += ' ';
    data += failure == core::TrialFailure::none ? std::string_view("success") : to_string(failure);
  }
  data += " n   (trials per outcome class)\n";
  for (const FailureBar& bar : failure_chart_bars(definition, records)) {
    data += gnuplot_quote(bar.label);
    for (const core::TrialFailure failure : classes) {
      data += ' ';
      data += std::to_string(bar.count(failure));
    }
    data += ' ';
    data += std::to_string(bar.trials.size());
    data += '\n';
  }
  return data;
}

std::string failure_chart_script(const ExperimentDefinition& definition,
                                 const std::vector<TrialRecord>& records,
                                 const std::filesystem::path& data_file,
                                 const std::filesystem::path& png_file,
                                 const ChartOptions& options) {
  const std::vector<core::TrialFailure> classes = failure_chart_classes(definition, records);
  std::size_t most = 1;
  for (const FailureBar& bar : failure_chart_bars(definition, records))
    most = std::max(most, bar.trials.size());
  std::string gp = gnuplot_png_header(png_file, options);
  gp += "set title " +
        gnuplot_quote("Trial outcomes by failure class (" + definition.name + "), label: n") + "\n";
  gp += "set ylabel \"Trials\"\nset yrange [0:" + std::to_string(most + most / 5 + 1) + "]\n";
  gp += "set grid ytics\nset key outside right top\n";
  gp += "set style data histograms\nset style histogram rowstacked\n";
  gp += "set style fill solid 0.85 border -1\nset boxwidth 0.7\nset xtics rotate by -20\n";
  gp += "plot ";
  for (std::size_t c = 0; c < classes.size(); ++c) {
    const std::string name =
        classes[c] == core::TrialFailure::none ? "success" : std::string(to_string(classes[c]));
    gp += (c == 0 ? gnuplot_quote(data_file.string()) : std::string("''")) + " using " +
          std::to_string(c + 2) + (c == 0 ? ":xtic(1)" : "") + " lc rgb " +
          gnuplot_quote(failure_class_colour(classes[c])) + " title " + gnuplot_quote(name) +
          ", \\\n     ";
  }
  const std::string n_column = std::to_string(classes.size() + 2);
  gp += "'' using 0:" + n_column + ":(sprintf(\"n=%d\", $" + n_column +
        ")) with labels center offset 0,0.8 notitle\n";
  return gp;
}

bool write_failure_chart(const std::filesystem::path& dir, const ExperimentDefinition& definition,
                         const std::vector<TrialRecord>& records, const ChartOptions& options,
                         std::ostream& log) {
  if (options.gnuplot.empty()) return false;
  std::ofstream(dir / "failure_classes.dat") << failure_chart_data(definition, records);
  std::ofstream(dir / "failure_classes.gp") << failure_chart_script(
      definition, records, "failure_classes.dat", "failure_classes.png", options);
  return run_gnuplot(dir, "failure_classes.gp", "failure_classes.png", options, log);
}

}  // namespace gv2r::exp
