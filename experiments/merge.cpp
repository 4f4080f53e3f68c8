#include "experiments/merge.hpp"

#include <map>

#include "core/common/error.hpp"
#include "experiments/tables_output.hpp"
#include "experiments/text_file.hpp"
#include "experiments/trial_plan.hpp"
#include "experiments/trials_csv.hpp"

namespace gv2r::exp {
namespace {

// config/<variant>.yaml files of a run folder, by file name.
std::map<std::string, std::string> read_configs(const std::filesystem::path& dir) {
  std::map<std::string, std::string> configs;
  const auto config_dir = dir / "config";
  if (!std::filesystem::is_directory(config_dir)) return configs;
  for (const auto& entry : std::filesystem::directory_iterator(config_dir))
    if (entry.path().extension() == ".yaml")
      configs[entry.path().filename().string()] = read_text(entry.path());
  return configs;
}

// The same, as compared between runs (comparable_variant_config).
std::map<std::string, std::string> comparable(std::map<std::string, std::string> configs) {
  for (auto& [name, text] : configs) text = comparable_variant_config(text);
  return configs;
}

}  // namespace

std::vector<TrialRecord> combine_trial_records(const std::vector<RecordSource>& sources) {
  std::vector<TrialRecord> combined;
  std::map<TrialId, std::pair<std::size_t, std::string>> seen;  // id -> (index, source name)
  const auto& columns = deterministic_columns();
  for (const auto& source : sources) {
    for (const auto& record : source.records) {
      const auto it = seen.find(record.id());
      if (it == seen.end()) {
        seen.emplace(record.id(), std::make_pair(combined.size(), source.name));
        combined.push_back(record);
        continue;
      }
      const auto first = deterministic_fields(combined[it->second.first]);
      const auto second = deterministic_fields(record);
      for (std::size_t i = 0; i < first.size(); ++i) {
        const std::string where =
            it->second.second == source.name
                ? " appears twice in " + source.name + " with different results"
                : " differs between " + it->second.second + " and " + source.name;
        core::require_input(first[i] == second[i], "trial " + record.id().to_string() + where +
                                                       " (column '" + columns[i] + "': '" +
                                                       first[i] + "' vs '" + second[i] + "')");
      }
    }
  }
  return combined;
}

MergeSummary merge_runs(const std::vector<std::filesystem::path>& inputs,
                        const std::filesystem::path& out, const ChartOptions& chart,
                        std::ostream& log) {
  core::require_input(!inputs.empty(), "merge: no input folders");
  MergeSummary summary;
  std::string definition_text;
  std::map<std::string, std::string> configs;
  std::vector<RecordSource> sources;
  for (const auto& dir : inputs) {
    const auto definition_path = dir / "definition.yaml";
    const auto csv_path = dir / "trials.csv";
    core::require_input(std::filesystem::exists(csv_path),
                        csv_path.string() + ": missing (not an experiment output folder)");
    const std::string text = read_text(definition_path);
    const auto dir_configs = read_configs(dir);
    if (sources.empty()) {
      definition_text = text;
      configs = dir_configs;
    } else {
      core::require_input(text == definition_text,
                          definition_path.string() + ": differs from " +
                              (inputs.front() / "definition.yaml").string() +
                              " (merge only runs of one definition)");
      core::require_input(comparable(dir_configs) == comparable(configs),
                          (dir / "config").string() + ": resolved variant configs differ from " +
                              (inputs.front() / "config").string() +
                              " (the runs used different --config/--set)");
    }
    TrialsCsv csv = read_trials_csv(csv_path);
    if (csv.dropped_partial_line)
      log << "warning: " << csv_path.string() << " ends in a torn row (a crash); it was ignored\n";
    summary.rows_read += static_cast<int>(csv.records.size());
    sources.push_back({csv_path.string(), std::move(csv.records)});
  }
  summary.inputs = static_cast<int>(inputs.size());
  const ExperimentDefinition definition =
      parse_definition(definition_text, (inputs.front() / "definition.yaml").string(),
                       DefinitionChecks{nullptr, false});
  std::vector<TrialRecord> records = combine_trial_records(sources);
  sort_in_definition_order(definition, records);

  std::filesystem::create_directories(out);
  write_text_atomic(out / "definition.yaml", definition_text);
  for (const auto& [name, text] : configs) write_text_atomic(out / "config" / name, text);
  write_trials_csv(out / "trials.csv", records);
  write_tables(out, definition, records, chart, log);
  summary.rows_written = static_cast<int>(records.size());
  summary.planned = definition.planned_trial_count();
  return summary;
}

}  // namespace gv2r::exp
