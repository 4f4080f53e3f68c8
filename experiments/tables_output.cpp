#include "experiments/tables_output.hpp"

#include <fstream>

#include "core/common/error.hpp"
#include "experiments/failure_chart.hpp"
#include "experiments/merge.hpp"
#include "experiments/table_builder.hpp"
#include "experiments/table_render.hpp"
#include "experiments/trials_csv.hpp"

namespace gv2r::exp {
namespace {

void write_text(const std::filesystem::path& path, const std::string& text) {
  const std::filesystem::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    if (!out.good()) throw std::runtime_error(tmp.string() + ": cannot write");
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace

std::vector<std::filesystem::path> write_tables(const std::filesystem::path& dir,
                                                const ExperimentDefinition& definition,
                                                const std::vector<TrialRecord>& records,
                                                const ChartOptions& chart, std::ostream& log) {
  std::filesystem::create_directories(dir);
  std::vector<std::filesystem::path> written;
  std::string all_markdown = "# " + definition.name + "\n\n";
  for (const auto& spec : definition.tables) {
    const BuiltTable table = build_table(definition, spec, records);
    const std::string markdown = render_markdown(definition, table);
    all_markdown += markdown + "\n";
    for (const auto& [extension, text] : {std::pair<std::string, std::string>{".md", markdown},
                                          {".csv", render_csv(table)},
                                          {".tex", render_latex(definition, table)}}) {
      const auto path = dir / (spec.name + extension);
      write_text(path, text);
      written.push_back(path);
    }
  }
  write_text(dir / "tables.md", all_markdown);
  written.push_back(dir / "tables.md");
  if (definition.chart && wants_success_chart(definition) &&
      write_success_chart(dir, definition, records, chart, log))
    written.push_back(dir / "success_rates.png");
  if (definition.chart && wants_failure_chart(definition) &&
      write_failure_chart(dir, definition, records, chart, log))
    written.push_back(dir / "failure_classes.png");
  return written;
}

std::vector<TrialRecord> read_experiment_trials(const std::filesystem::path& csv_path,
                                                std::ostream& log) {
  TrialsCsv csv = read_trials_csv(csv_path);
  if (csv.dropped_partial_line)
    log << "warning: " << csv_path.string() << " ends in a torn row (a crash); it was ignored\n";
  // A trial appended twice (e.g. by hand-merged files) is one trial: counted once when both
  // rows agree, refused when they do not.
  const std::size_t rows = csv.records.size();
  const std::vector<TrialRecord> records =
      combine_trial_records({{csv_path.string(), std::move(csv.records)}});
  if (records.size() < rows)
    log << "warning: " << csv_path.string() << " repeats " << rows - records.size()
        << " trial row(s) with the same result; each trial is counted once\n";
  return records;
}

std::vector<std::filesystem::path> regenerate_tables(const std::filesystem::path& dir,
                                                     const std::filesystem::path& definition_file,
                                                     const ChartOptions& chart, std::ostream& log) {
  const auto csv_path = dir / "trials.csv";
  core::require_input(std::filesystem::exists(csv_path),
                      csv_path.string() + ": missing (not an experiment output folder)");
  const auto definition_path = definition_file.empty() ? dir / "definition.yaml" : definition_file;
  const ExperimentDefinition definition =
      read_definition_file(definition_path, DefinitionChecks{nullptr, false});
  return write_tables(dir, definition, read_experiment_trials(csv_path, log), chart, log);
}

}  // namespace gv2r::exp
