#pragma once
// An experiment definition (experiments/<name>.yaml): which tasks, how many trials, which
// seeds, which variants (a method + config overrides) and how the results are tabulated. It
// is data, not code: users write new ones without recompiling. Format (every key is checked;
// an unknown key is an error):
//
//   name: filter_ablation            # [a-z0-9_]+, names the outputs
//   description: "..."               # optional
//   paper: "Table tab:filter_ablation"  # optional: the paper's table/figure it reproduces
//   tasks: [pouring, lifting, delivery, sweeping]
//   trials_per_task: 20              # 1..10000
//   base_seed: 1000                  # optional (0); trial seeds derive from it
//   (trial_identity.hpp) perturb: [fixed]                 # optional ([fixed]): fixed | mild |
//   moderate, one or a list config:                          # optional: overrides for every
//   variant
//     tracking.tracker: lk
//   variants:
//     - name: without_filter         # [a-z0-9_]+, unique
//       label: "w/o filter"          # optional display label
//       method: genvid2robot         # a registered method (method_registry.hpp)
//       overrides:                   # optional `section.key: value`, validated against the config
//         verify.filter: false
//   tables:                          # optional (default: one `success` table, variants x tasks)
//     - name: success                # [a-z0-9_]+: outputs <name>.md, <name>.csv, <name>.tex
//       caption: "..."
//       rows: variant                # variant | task | perturb | metric | failure
//       columns: task                # the same choices, different from rows
//       metric: success              # cell metric when neither axis is `metric` (default success)
//       metrics: [anchor_survival]   # the entries of a `metric` axis (metrics.hpp ids)
//       total_row: false             # add an "All" row pooling the trials of each column
//       total_column: false          # add an "All" column pooling the trials of each row
//       bold_best: true              # bold the best value per column (per row for metric rows)
//       labels: {delivery: Delivery} # display labels by id
//       paper_values:                # the paper's numbers, shown beside the simulated table
//         without_filter: {pouring: "75%"}
//   chart: true                      # optional (true): success-rate bar chart PNG (gnuplot)
//
// Axes that are neither rows nor columns are pooled: e.g. rows: variant, columns: metric
// averages over all tasks and perturbation levels.

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "core/config/config.hpp"
#include "experiments/config_override.hpp"
#include "experiments/method_registry.hpp"

namespace gv2r::exp {

enum class TableAxis { variant, task, perturb, metric, failure };
std::string_view to_string(TableAxis axis);

/// Id of the pooled "All" row/column (total_row / total_column) in labels and paper_values.
inline constexpr const char* kTotalId = "all";

struct TableSpec {
  std::string name;
  std::string caption;
  TableAxis rows = TableAxis::variant;
  TableAxis columns = TableAxis::task;
  std::string metric = "success";
  std::vector<std::string> metrics;
  bool total_row = false;
  bool total_column = false;
  bool bold_best = false;
  std::map<std::string, std::string> labels;
  std::map<std::string, std::map<std::string, std::string>>
      paper_values;  // row id -> column id -> text
};

struct Variant {
  std::string name;
  std::string label;  // empty = name
  std::string method;
  std::vector<ConfigOverride> overrides;
  const std::string& display_label() const { return label.empty() ? name : label; }
};

struct ExperimentDefinition {
  std::string name;
  std::string description;
  std::string paper;
  std::vector<std::string> tasks;
  int trials_per_task = 0;
  std::uint64_t base_seed = 0;
  std::vector<std::string> perturb{"fixed"};
  std::vector<ConfigOverride> config;
  std::vector<Variant> variants;
  std::vector<TableSpec> tables;
  bool chart = true;

  /// Nullptr when there is no such variant.
  const Variant* find_variant(const std::string& name) const;
  /// variants x tasks x perturb x trials_per_task.
  int planned_trial_count() const;
};

/// Which checks parse_definition makes beyond the format itself.
struct DefinitionChecks {
  /// Variant methods must be registered here; nullptr skips the check (tables and merge
  /// read a finished run's definition.yaml without needing the methods).
  const MethodRegistry* methods = nullptr;
  /// Config overrides are checked against the compiled-in defaults.
  bool validate_config = true;
};

/// Parses and validates a definition. Throws core::InputError with one line:
/// "<origin>: <problem>[; <problem>...]", every problem naming its key, e.g.
/// "x.yaml: variants[1].method: unknown method 'foo' (registered: genvid2robot)".
ExperimentDefinition parse_definition(const std::string& yaml_text, const std::string& origin,
                                      const DefinitionChecks& checks);
/// Reads and parses a file (origin = its path). Throws core::InputError.
ExperimentDefinition read_definition_file(const std::filesystem::path& path,
                                          const DefinitionChecks& checks);

/// The resolved definition as YAML (every default filled in); parse_definition reads it back
/// to an equal definition. Written as definition.yaml beside a run's outputs.
std::string definition_to_yaml(const ExperimentDefinition& definition);

/// The configuration one variant's trials run with: `base` (defaults + the user's --config /
/// --set), then the definition's `config`, then the variant's overrides. Throws
/// core::InputError naming the variant and key.
core::Config resolve_variant_config(const core::Config& base,
                                    const ExperimentDefinition& definition, const Variant& variant);

/// A resolved variant config (YAML text) as compared between runs of one experiment (resume,
/// merge): without the `experiments` section, which configures the runner and the tables, not
/// the trials.
std::string comparable_variant_config(const std::string& yaml_text);

/// Display label of an entry of an axis: the table's `labels`, else the variant's label, the
/// metric's label, "Tool Delivery", "Workspace limit", ...; "All" for kTotalId.
std::string axis_entry_label(const ExperimentDefinition& definition, const TableSpec& table,
                             TableAxis axis, const std::string& id);
/// The ids along an axis of a table, in order (without the total).
std::vector<std::string> axis_entries(const ExperimentDefinition& definition,
                                      const TableSpec& table, TableAxis axis);

}  // namespace gv2r::exp
