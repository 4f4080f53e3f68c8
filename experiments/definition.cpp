#include "experiments/definition.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <optional>
#include <set>

#include "core/common/error.hpp"
#include "core/config/yaml_keys.hpp"
#include "core/io/text_file.hpp"
#include "experiments/metrics.hpp"
#include "experiments/trial_identity.hpp"

namespace gv2r::exp {
namespace {

// Collects every problem of a definition, each naming its key, to report them at once.
class Problems {
 public:
  void add(const std::string& key, const std::string& message) {
    list_.push_back(key.empty() ? message : key + ": " + message);
  }
  void add_plain(const std::string& message) { list_.push_back(message); }
  bool empty() const { return list_.empty(); }
  std::string joined() const {
    std::string text;
    for (const auto& p : list_) text += (text.empty() ? "" : "; ") + p;
    return text;
  }

 private:
  std::vector<std::string> list_;
};

std::string child_key(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

std::string index_key(const std::string& parent, std::size_t index) {
  return parent + "[" + std::to_string(index) + "]";
}

std::string emit_flow(const YAML::Node& node) {
  YAML::Emitter out;
  out << YAML::Flow << node;
  return out.c_str();
}

bool is_identifier(const std::string& text) {
  return !text.empty() && std::all_of(text.begin(), text.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
  });
}

// Unknown keys of a mapping are problems; returns false when `node` is not a mapping.
bool check_map(const YAML::Node& node, const std::string& key, const std::set<std::string>& allowed,
               Problems& problems) {
  if (!node.IsMap()) {
    problems.add(key, "must be a mapping");
    return false;
  }
  for (const auto& item : node) {
    const std::string name = item.first.as<std::string>();
    if (!allowed.count(name)) problems.add_plain("unknown key '" + child_key(key, name) + "'");
  }
  return true;
}

bool read_string(const YAML::Node& node, const std::string& key, std::string& out,
                 Problems& problems) {
  if (!node.IsScalar()) {
    problems.add(key, "must be a single value, got " + emit_flow(node));
    return false;
  }
  out = node.Scalar();
  return true;
}

bool read_identifier(const YAML::Node& node, const std::string& key, std::string& out,
                     Problems& problems) {
  if (!read_string(node, key, out, problems)) return false;
  if (!is_identifier(out)) {
    problems.add(key, "'" + out + "' must be lower_snake_case ([a-z0-9_]+)");
    return false;
  }
  return true;
}

template <typename T>
bool read_number(const YAML::Node& node, const std::string& key, T& out, Problems& problems,
                 const std::string& what) {
  try {
    if (!node.IsScalar()) throw YAML::Exception(YAML::Mark(), "");
    out = node.as<T>();
    return true;
  } catch (const YAML::Exception&) {
    problems.add(key, "must be " + what + ", got " + emit_flow(node));
    return false;
  }
}

bool read_bool(const YAML::Node& node, const std::string& key, bool& out, Problems& problems) {
  return read_number(node, key, out, problems, "true or false");
}

// A single value or a list of values.
std::vector<std::string> read_string_list(const YAML::Node& node, const std::string& key,
                                          Problems& problems) {
  std::vector<std::string> values;
  if (node.IsScalar()) {
    values.push_back(node.Scalar());
  } else if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i) {
      std::string value;
      if (read_string(node[i], index_key(key, i), value, problems)) values.push_back(value);
    }
  } else {
    problems.add(key, "must be a value or a list of values");
  }
  return values;
}

void check_choices(const std::vector<std::string>& values, const std::vector<std::string>& known,
                   const std::string& key, const std::string& what, Problems& problems) {
  std::set<std::string> seen;
  for (const auto& value : values) {
    if (std::find(known.begin(), known.end(), value) == known.end()) {
      std::string list;
      for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
      problems.add(key, "unknown " + what + " '" + value + "' (one of: " + list + ")");
    }
    if (!seen.insert(value).second) problems.add(key, what + " '" + value + "' listed twice");
  }
}

std::vector<ConfigOverride> read_overrides(const YAML::Node& node, const std::string& key,
                                           bool validate, const core::Config& reference,
                                           Problems& problems) {
  std::vector<ConfigOverride> overrides;
  if (!node.IsMap()) {
    problems.add(key, "must be a mapping of section.key: value");
    return overrides;
  }
  for (const auto& item : node) {
    ConfigOverride override_{item.first.as<std::string>(), emit_flow(item.second)};
    if (item.second.IsMap()) {
      problems.add(child_key(key, override_.key),
                   "write overrides as `section.key: value` pairs, not nested mappings");
      continue;
    }
    if (validate) {
      const std::string problem = check_config_override(reference, override_);
      if (!problem.empty()) {
        problems.add(key, problem);
        continue;
      }
    }
    overrides.push_back(override_);
  }
  return overrides;
}

std::optional<TableAxis> parse_axis(const std::string& text) {
  for (const TableAxis axis : {TableAxis::variant, TableAxis::task, TableAxis::perturb,
                               TableAxis::metric, TableAxis::failure})
    if (to_string(axis) == text) return axis;
  return std::nullopt;
}

bool has_axis(const TableSpec& table, TableAxis axis) {
  return table.rows == axis || table.columns == axis;
}

bool contains_id(const std::vector<std::string>& ids, const std::string& id) {
  return std::find(ids.begin(), ids.end(), id) != ids.end();
}

// Reads `rows` and `columns`; returns false when either is missing or unknown.
bool read_table_axes(const YAML::Node& node, const std::string& key, TableSpec& table,
                     Problems& problems) {
  bool axes_ok = true;
  for (const auto& [field, axis] :
       {std::pair<const char*, TableAxis*>{"rows", &table.rows}, {"columns", &table.columns}}) {
    const std::string field_key = child_key(key, field);
    std::string text;
    if (!node[field]) {
      problems.add(key, std::string("missing key '") + field + "'");
      axes_ok = false;
    } else if (read_string(node[field], field_key, text, problems)) {
      const auto parsed = parse_axis(text);
      if (parsed) {
        *axis = *parsed;
      } else {
        problems.add(field_key, "unknown axis '" + text +
                                    "' (one of: variant, task, perturb, metric, failure)");
        axes_ok = false;
      }
    } else {
      axes_ok = false;
    }
  }
  if (axes_ok && table.rows == table.columns)
    problems.add(key, "rows and columns are both '" + std::string(to_string(table.rows)) + "'");
  if (axes_ok && has_axis(table, TableAxis::metric) && has_axis(table, TableAxis::failure))
    problems.add(key, "a failure axis shows counts; it cannot be combined with a metric axis");
  return axes_ok;
}

// Reads `metric` (the value of every cell) and `metrics` (the entries of a metric axis).
void read_table_metrics(const YAML::Node& node, const std::string& key, bool axes_ok,
                        TableSpec& table, Problems& problems) {
  const bool has_metric_axis = has_axis(table, TableAxis::metric);
  const bool has_failure_axis = has_axis(table, TableAxis::failure);
  if (node["metric"]) {
    const std::string metric_key = child_key(key, "metric");
    if (read_string(node["metric"], metric_key, table.metric, problems) &&
        !find_metric(table.metric))
      problems.add(metric_key,
                   "unknown metric '" + table.metric + "' (one of: " + metric_names() + ")");
    if (has_metric_axis || has_failure_axis)
      problems.add(metric_key, "not used when an axis is 'metric' or 'failure'");
  }
  if (node["metrics"]) {
    const std::string metrics_key = child_key(key, "metrics");
    table.metrics = read_string_list(node["metrics"], metrics_key, problems);
    for (const auto& metric : table.metrics)
      if (!find_metric(metric))
        problems.add(metrics_key,
                     "unknown metric '" + metric + "' (one of: " + metric_names() + ")");
    if (!has_metric_axis) problems.add(metrics_key, "only used when an axis is 'metric'");
  } else if (axes_ok && has_metric_axis) {
    problems.add(key, "missing key 'metrics' (the entries of the metric axis)");
  }
}

// Reads `total_row`, `total_column` and `bold_best`.
void read_table_flags(const YAML::Node& node, const std::string& key, TableSpec& table,
                      Problems& problems) {
  if (node["total_row"])
    read_bool(node["total_row"], child_key(key, "total_row"), table.total_row, problems);
  if (node["total_column"])
    read_bool(node["total_column"], child_key(key, "total_column"), table.total_column, problems);
  if (table.total_row && table.rows == TableAxis::metric)
    problems.add(child_key(key, "total_row"), "rows are metrics; there is nothing to pool");
  if (table.total_column && table.columns == TableAxis::metric)
    problems.add(child_key(key, "total_column"), "columns are metrics; there is nothing to pool");
  if (node["bold_best"])
    read_bool(node["bold_best"], child_key(key, "bold_best"), table.bold_best, problems);
}

// The entry ids of one axis of `table`, with the pooled total when the table has one.
std::vector<std::string> known_axis_ids(const ExperimentDefinition& definition,
                                        const TableSpec& table, TableAxis axis, bool with_total) {
  auto ids = axis_entries(definition, table, axis);
  if (with_total) ids.push_back(kTotalId);
  return ids;
}

void read_table_labels(const YAML::Node& labels, const std::string& labels_key,
                       const std::vector<std::string>& row_ids,
                       const std::vector<std::string>& column_ids, TableSpec& table,
                       Problems& problems) {
  if (!labels.IsMap()) {
    problems.add(labels_key, "must be a mapping of id: label");
    return;
  }
  for (const auto& item : labels) {
    const std::string id = item.first.as<std::string>();
    const std::string entry_key = child_key(labels_key, id);
    if (!contains_id(row_ids, id) && !contains_id(column_ids, id)) {
      problems.add(entry_key, "no row or column has this id");
      continue;
    }
    std::string label;
    if (read_string(item.second, entry_key, label, problems)) table.labels[id] = label;
  }
}

void read_table_paper_values(const YAML::Node& values, const std::string& values_key,
                             const std::vector<std::string>& row_ids,
                             const std::vector<std::string>& column_ids, TableSpec& table,
                             Problems& problems) {
  if (!values.IsMap()) {
    problems.add(values_key, "must be a mapping of row id: {column id: text}");
    return;
  }
  for (const auto& row : values) {
    const std::string row_id = row.first.as<std::string>();
    const std::string row_key = child_key(values_key, row_id);
    if (!contains_id(row_ids, row_id)) problems.add(row_key, "no row has this id");
    if (!row.second.IsMap()) {
      problems.add(row_key, "must be a mapping of column id: text");
      continue;
    }
    for (const auto& cell : row.second) {
      const std::string column_id = cell.first.as<std::string>();
      const std::string cell_key = child_key(row_key, column_id);
      if (!contains_id(column_ids, column_id)) problems.add(cell_key, "no column has this id");
      std::string text;
      if (read_string(cell.second, cell_key, text, problems))
        table.paper_values[row_id][column_id] = text;
    }
  }
}

TableSpec read_table(const YAML::Node& node, const std::string& key,
                     const ExperimentDefinition& definition, Problems& problems) {
  TableSpec table;
  if (!check_map(node, key,
                 {"name", "caption", "rows", "columns", "metric", "metrics", "total_row",
                  "total_column", "bold_best", "labels", "paper_values"},
                 problems))
    return table;
  if (node["name"])
    read_identifier(node["name"], child_key(key, "name"), table.name, problems);
  else
    problems.add(key, "missing key 'name'");
  if (node["caption"])
    read_string(node["caption"], child_key(key, "caption"), table.caption, problems);
  const bool axes_ok = read_table_axes(node, key, table, problems);
  read_table_metrics(node, key, axes_ok, table, problems);
  read_table_flags(node, key, table, problems);
  if (!axes_ok || !problems.empty()) return table;

  // Labels and paper values must name entries that exist on the table's axes.
  const auto row_ids = known_axis_ids(definition, table, table.rows, table.total_row);
  const auto column_ids = known_axis_ids(definition, table, table.columns, table.total_column);
  if (node["labels"])
    read_table_labels(node["labels"], child_key(key, "labels"), row_ids, column_ids, table,
                      problems);
  if (node["paper_values"])
    read_table_paper_values(node["paper_values"], child_key(key, "paper_values"), row_ids,
                            column_ids, table, problems);
  return table;
}

Variant read_variant(const YAML::Node& node, const std::string& key, const DefinitionChecks& checks,
                     const core::Config& reference, Problems& problems) {
  Variant variant;
  if (!check_map(node, key, {"name", "label", "method", "overrides"}, problems)) return variant;
  if (node["name"])
    read_identifier(node["name"], child_key(key, "name"), variant.name, problems);
  else
    problems.add(key, "missing key 'name'");
  if (node["label"]) read_string(node["label"], child_key(key, "label"), variant.label, problems);
  if (node["method"]) {
    const std::string method_key = child_key(key, "method");
    if (read_string(node["method"], method_key, variant.method, problems) && checks.methods) {
      try {
        checks.methods->get(variant.method, method_key);
      } catch (const core::InputError& e) {
        problems.add_plain(e.what());
      }
    }
  } else {
    problems.add(key, "missing key 'method'");
  }
  if (node["overrides"])
    variant.overrides = read_overrides(node["overrides"], child_key(key, "overrides"),
                                       checks.validate_config, reference, problems);
  return variant;
}

}  // namespace

std::string_view to_string(TableAxis axis) {
  switch (axis) {
    case TableAxis::variant:
      return "variant";
    case TableAxis::task:
      return "task";
    case TableAxis::perturb:
      return "perturb";
    case TableAxis::metric:
      return "metric";
    case TableAxis::failure:
      return "failure";
  }
  return "variant";
}

const Variant* ExperimentDefinition::find_variant(const std::string& variant_name) const {
  for (const auto& variant : variants)
    if (variant.name == variant_name) return &variant;
  return nullptr;
}

int ExperimentDefinition::planned_trial_count() const {
  return static_cast<int>(variants.size() * tasks.size() * perturb.size()) * trials_per_task;
}

namespace {

YAML::Node load_definition_yaml(const std::string& yaml_text, const std::string& origin) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw core::InputError(origin + ": not valid YAML (line " + std::to_string(e.mark.line + 1) +
                           ": " + e.msg + ")");
  }
  core::require_unique_keys(root, origin);
  return root;
}

// Reads `name`, `description` and `paper`.
void read_identity(const YAML::Node& root, ExperimentDefinition& definition, Problems& problems) {
  if (root["name"])
    read_identifier(root["name"], "name", definition.name, problems);
  else
    problems.add_plain("missing key 'name'");
  if (root["description"])
    read_string(root["description"], "description", definition.description, problems);
  if (root["paper"]) read_string(root["paper"], "paper", definition.paper, problems);
}

// Reads what is run: `tasks`, `trials_per_task`, `base_seed` and `perturb`.
void read_trial_plan(const YAML::Node& root, ExperimentDefinition& definition, Problems& problems) {
  if (root["tasks"]) {
    definition.tasks = read_string_list(root["tasks"], "tasks", problems);
    check_choices(definition.tasks, known_tasks(), "tasks", "task", problems);
    if (definition.tasks.empty()) problems.add("tasks", "lists no task");
  } else {
    problems.add_plain("missing key 'tasks'");
  }
  if (root["trials_per_task"]) {
    if (read_number(root["trials_per_task"], "trials_per_task", definition.trials_per_task,
                    problems, "a whole number") &&
        (definition.trials_per_task < 1 || definition.trials_per_task > kSeedStridePerTask))
      problems.add("trials_per_task", "must be between 1 and " +
                                          std::to_string(kSeedStridePerTask) + ", got " +
                                          std::to_string(definition.trials_per_task));
  } else {
    problems.add_plain("missing key 'trials_per_task'");
  }
  if (root["base_seed"]) {
    long long seed = 0;
    if (read_number(root["base_seed"], "base_seed", seed, problems, "a whole number")) {
      if (seed < 0)
        problems.add("base_seed", "must not be negative");
      else
        definition.base_seed = static_cast<std::uint64_t>(seed);
    }
  }
  if (root["perturb"]) {
    definition.perturb = read_string_list(root["perturb"], "perturb", problems);
    check_choices(definition.perturb, known_perturb_levels(), "perturb", "perturbation level",
                  problems);
    if (definition.perturb.empty()) problems.add("perturb", "lists no level");
  }
}

void read_variants(const YAML::Node& root, const DefinitionChecks& checks,
                   const core::Config& reference, ExperimentDefinition& definition,
                   Problems& problems) {
  if (!root["variants"]) {
    problems.add_plain("missing key 'variants'");
    return;
  }
  const YAML::Node variants = root["variants"];
  if (!variants.IsSequence() || variants.size() == 0) {
    problems.add("variants", "must be a non-empty list");
    return;
  }
  std::set<std::string> names;
  for (std::size_t i = 0; i < variants.size(); ++i) {
    const std::string key = index_key("variants", i);
    Variant variant = read_variant(variants[i], key, checks, reference, problems);
    if (!variant.name.empty() && !names.insert(variant.name).second)
      problems.add(child_key(key, "name"), "variant '" + variant.name + "' defined twice");
    definition.variants.push_back(std::move(variant));
  }
}

// Tables refer to variants and tasks: they are read once those are valid. Without `tables`
// the definition has one table, the success rate per task.
void read_tables(const YAML::Node& root, ExperimentDefinition& definition, Problems& problems) {
  if (!root["tables"]) {
    TableSpec table;
    table.name = "success";
    table.caption = "Success rate per task";
    definition.tables.push_back(table);
    return;
  }
  if (!problems.empty()) return;
  const YAML::Node tables = root["tables"];
  if (!tables.IsSequence() || tables.size() == 0) {
    problems.add("tables", "must be a non-empty list");
    return;
  }
  std::set<std::string> names;
  for (std::size_t i = 0; i < tables.size(); ++i) {
    const std::string key = index_key("tables", i);
    TableSpec table = read_table(tables[i], key, definition, problems);
    if (!table.name.empty() && !names.insert(table.name).second)
      problems.add(child_key(key, "name"), "table '" + table.name + "' defined twice");
    definition.tables.push_back(std::move(table));
  }
}

}  // namespace

ExperimentDefinition parse_definition(const std::string& yaml_text, const std::string& origin,
                                      const DefinitionChecks& checks) {
  const YAML::Node root = load_definition_yaml(yaml_text, origin);
  Problems problems;
  ExperimentDefinition definition;
  if (!check_map(root, "",
                 {"name", "description", "paper", "tasks", "trials_per_task", "base_seed",
                  "perturb", "config", "variants", "tables", "chart"},
                 problems))
    throw core::InputError(origin + ": the definition must be a mapping of keys to values");

  read_identity(root, definition, problems);
  read_trial_plan(root, definition, problems);
  const core::Config reference;
  if (root["config"])
    definition.config =
        read_overrides(root["config"], "config", checks.validate_config, reference, problems);
  read_variants(root, checks, reference, definition, problems);
  if (root["chart"]) read_bool(root["chart"], "chart", definition.chart, problems);
  read_tables(root, definition, problems);
  if (!problems.empty()) throw core::InputError(origin + ": " + problems.joined());
  return definition;
}

ExperimentDefinition read_definition_file(const std::filesystem::path& path,
                                          const DefinitionChecks& checks) {
  return parse_definition(core::require_file_text(path, "cannot open experiment definition"),
                          path.string(), checks);
}

namespace {

void emit_overrides(YAML::Emitter& out, const std::vector<ConfigOverride>& overrides) {
  out << YAML::BeginMap;
  for (const auto& override_ : overrides)
    out << YAML::Key << override_.key << YAML::Value << YAML::Load(override_.value_yaml);
  out << YAML::EndMap;
}

}  // namespace

std::string definition_to_yaml(const ExperimentDefinition& definition) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "name" << YAML::Value << definition.name;
  out << YAML::Key << "description" << YAML::Value << definition.description;
  out << YAML::Key << "paper" << YAML::Value << definition.paper;
  out << YAML::Key << "tasks" << YAML::Value << YAML::Flow << definition.tasks;
  out << YAML::Key << "trials_per_task" << YAML::Value << definition.trials_per_task;
  out << YAML::Key << "base_seed" << YAML::Value << definition.base_seed;
  out << YAML::Key << "perturb" << YAML::Value << YAML::Flow << definition.perturb;
  out << YAML::Key << "config" << YAML::Value;
  emit_overrides(out, definition.config);
  out << YAML::Key << "variants" << YAML::Value << YAML::BeginSeq;
  for (const auto& variant : definition.variants) {
    out << YAML::BeginMap;
    out << YAML::Key << "name" << YAML::Value << variant.name;
    out << YAML::Key << "label" << YAML::Value << variant.display_label();
    out << YAML::Key << "method" << YAML::Value << variant.method;
    out << YAML::Key << "overrides" << YAML::Value;
    emit_overrides(out, variant.overrides);
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
  out << YAML::Key << "tables" << YAML::Value << YAML::BeginSeq;
  for (const auto& table : definition.tables) {
    out << YAML::BeginMap;
    out << YAML::Key << "name" << YAML::Value << table.name;
    out << YAML::Key << "caption" << YAML::Value << table.caption;
    out << YAML::Key << "rows" << YAML::Value << std::string(to_string(table.rows));
    out << YAML::Key << "columns" << YAML::Value << std::string(to_string(table.columns));
    const bool metric_axis = table.rows == TableAxis::metric || table.columns == TableAxis::metric;
    const bool failure_axis =
        table.rows == TableAxis::failure || table.columns == TableAxis::failure;
    if (metric_axis)
      out << YAML::Key << "metrics" << YAML::Value << YAML::Flow << table.metrics;
    else if (!failure_axis)
      out << YAML::Key << "metric" << YAML::Value << table.metric;
    out << YAML::Key << "total_row" << YAML::Value << table.total_row;
    out << YAML::Key << "total_column" << YAML::Value << table.total_column;
    out << YAML::Key << "bold_best" << YAML::Value << table.bold_best;
    out << YAML::Key << "labels" << YAML::Value << YAML::BeginMap;
    for (const auto& [id, label] : table.labels) out << YAML::Key << id << YAML::Value << label;
    out << YAML::EndMap;
    out << YAML::Key << "paper_values" << YAML::Value << YAML::BeginMap;
    for (const auto& [row, cells] : table.paper_values) {
      out << YAML::Key << row << YAML::Value << YAML::Flow << YAML::BeginMap;
      for (const auto& [column, text] : cells) out << YAML::Key << column << YAML::Value << text;
      out << YAML::EndMap;
    }
    out << YAML::EndMap;
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
  out << YAML::Key << "chart" << YAML::Value << definition.chart;
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

core::Config resolve_variant_config(const core::Config& base,
                                    const ExperimentDefinition& definition,
                                    const Variant& variant) {
  // A deep copy: YAML nodes share storage, and each variant's config must be its own.
  core::Config config;
  config.merge_yaml(base.to_yaml(), "resolved config");
  apply_config_overrides(config, definition.config, definition.name + ": config");
  apply_config_overrides(config, variant.overrides,
                         definition.name + ": variant " + variant.name + ": overrides");
  return config;
}

std::string comparable_variant_config(const std::string& yaml_text) {
  YAML::Node root = YAML::Load(yaml_text);
  if (root.IsMap()) root.remove("experiments");
  YAML::Emitter out;
  out << root;
  return out.c_str();
}

namespace {

std::string default_task_label(const std::string& task) {
  if (task == "pouring") return "Pouring";
  if (task == "lifting") return "Lifting";
  if (task == "delivery") return "Tool Delivery";
  if (task == "sweeping") return "Sweeping";
  return task;
}

std::string default_failure_label(const std::string& id) {
  if (id == "success") return "Success";
  std::string label = id;
  std::replace(label.begin(), label.end(), '_', ' ');
  if (!label.empty()) label[0] = static_cast<char>(label[0] - 'a' + 'A');
  return label;
}

}  // namespace

std::vector<std::string> axis_entries(const ExperimentDefinition& definition,
                                      const TableSpec& table, TableAxis axis) {
  std::vector<std::string> ids;
  switch (axis) {
    case TableAxis::variant:
      for (const auto& variant : definition.variants) ids.push_back(variant.name);
      break;
    case TableAxis::task:
      ids = definition.tasks;
      break;
    case TableAxis::perturb:
      ids = definition.perturb;
      break;
    case TableAxis::metric:
      ids = table.metrics;
      break;
    case TableAxis::failure:
      ids.push_back("success");
      for (const core::TrialFailure failure : core::all_trial_failures())
        if (failure != core::TrialFailure::none) ids.emplace_back(to_string(failure));
      break;
  }
  return ids;
}

std::string axis_entry_label(const ExperimentDefinition& definition, const TableSpec& table,
                             TableAxis axis, const std::string& id) {
  if (const auto it = table.labels.find(id); it != table.labels.end()) return it->second;
  if (id == kTotalId) return "All";
  switch (axis) {
    case TableAxis::variant:
      if (const Variant* variant = definition.find_variant(id)) return variant->display_label();
      return id;
    case TableAxis::task:
      return default_task_label(id);
    case TableAxis::perturb:
      return default_failure_label(id);  // "fixed" -> "Fixed"
    case TableAxis::metric:
      if (const MetricInfo* metric = find_metric(id)) return metric->label;
      return id;
    case TableAxis::failure:
      return default_failure_label(id);
  }
  return id;
}

}  // namespace gv2r::exp
