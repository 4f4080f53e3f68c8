#include "experiments/definition.hpp"

#include <gtest/gtest.h>

#include "core/common/error.hpp"
#include "experiments/metrics.hpp"
#include "test_support.hpp"

namespace gv2r::exp {
namespace {

using testing::fake_registry;
using testing::small_definition_yaml;

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// The one-line message of parsing `yaml`, or "" when it parses.
std::string parse_error(const std::string& yaml) {
  const MethodRegistry registry = fake_registry();
  try {
    parse_definition(yaml, "bad.yaml", DefinitionChecks{&registry, true});
  } catch (const core::InputError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    return message;
  }
  return "";
}

TEST(Definition, ParsesTheSmallDefinition) {
  const MethodRegistry registry = fake_registry();
  const ExperimentDefinition definition = testing::small_definition(registry);
  EXPECT_EQ(definition.name, "small");
  EXPECT_EQ(definition.tasks, (std::vector<std::string>{"pouring", "lifting"}));
  EXPECT_EQ(definition.trials_per_task, 2);
  EXPECT_EQ(definition.base_seed, 100u);
  EXPECT_EQ(definition.perturb, std::vector<std::string>{"fixed"});
  ASSERT_EQ(definition.variants.size(), 2u);
  EXPECT_EQ(definition.variants[0].display_label(), "Good");
  EXPECT_EQ(definition.variants[1].display_label(), "bad");
  ASSERT_EQ(definition.variants[1].overrides.size(), 1u);
  EXPECT_EQ(definition.variants[1].overrides[0], (ConfigOverride{"verify.filter", "false"}));
  ASSERT_EQ(definition.tables.size(), 3u);
  EXPECT_EQ(definition.tables[1].columns, TableAxis::metric);
  EXPECT_EQ(definition.tables[1].metrics.size(), 4u);
  EXPECT_EQ(definition.planned_trial_count(), 8);
}

TEST(Definition, ResolvedYamlReadsBackToTheSameDefinition) {
  const MethodRegistry registry = fake_registry();
  const ExperimentDefinition definition = testing::small_definition(registry);
  const std::string yaml = definition_to_yaml(definition);
  const ExperimentDefinition again =
      parse_definition(yaml, "definition.yaml", DefinitionChecks{&registry, true});
  EXPECT_EQ(definition_to_yaml(again), yaml);
  EXPECT_EQ(again.variants[1].overrides, definition.variants[1].overrides);
  EXPECT_EQ(again.tables[0].total_column, true);
}

TEST(Definition, DefaultsWhenOptionalKeysAreMissing) {
  const MethodRegistry registry = fake_registry();
  const auto definition = parse_definition(
      "name: minimal\ntasks: sweeping\ntrials_per_task: 1\nvariants: [{name: v, method: "
      "fake_good}]\n",
      "minimal.yaml", DefinitionChecks{&registry, true});
  EXPECT_EQ(definition.base_seed, 0u);
  EXPECT_EQ(definition.tasks, std::vector<std::string>{"sweeping"});
  ASSERT_EQ(definition.tables.size(), 1u);
  EXPECT_EQ(definition.tables[0].rows, TableAxis::variant);
  EXPECT_EQ(definition.tables[0].columns, TableAxis::task);
  EXPECT_EQ(definition.tables[0].metric, "success");
  EXPECT_TRUE(definition.chart);
}

TEST(Definition, VariantConfigLayersBaseDefinitionAndVariant) {
  const MethodRegistry registry = fake_registry();
  const auto definition = parse_definition(
      "name: layered\ntasks: [pouring]\ntrials_per_task: 1\n"
      "config: {verify.eps_mean_px: 4.0, anchors.strategy: uniform_mask}\n"
      "variants:\n  - {name: a, method: fake_good}\n"
      "  - {name: b, method: fake_good, overrides: {anchors.strategy: random}}\n",
      "layered.yaml", DefinitionChecks{&registry, true});
  core::Config base;
  base.set("verify.eps_max_px=10");
  const core::Config a = resolve_variant_config(base, definition, definition.variants[0]);
  const core::Config b = resolve_variant_config(base, definition, definition.variants[1]);
  EXPECT_DOUBLE_EQ(a.get<double>("verify.eps_max_px"), 10.0);
  EXPECT_DOUBLE_EQ(a.get<double>("verify.eps_mean_px"), 4.0);
  EXPECT_EQ(a.get<std::string>("anchors.strategy"), "uniform_mask");
  EXPECT_EQ(b.get<std::string>("anchors.strategy"), "random");
  // Resolving does not touch the base.
  EXPECT_EQ(base.get<std::string>("anchors.strategy"), "semantic");
}

TEST(Definition, UnknownMethodNamesTheKey) {
  const std::string message =
      parse_error(replaced(small_definition_yaml(), "method: fake_bad", "method: rekep"));
  EXPECT_EQ(message,
            "bad.yaml: variants[1].method: unknown method 'rekep' (registered: fake_bad, "
            "fake_good)");
}

TEST(Definition, UnknownKeysAnywhereNameTheKey) {
  EXPECT_EQ(parse_error(replaced(small_definition_yaml(), "base_seed:", "seed:")),
            "bad.yaml: unknown key 'seed'");
  EXPECT_EQ(parse_error(replaced(small_definition_yaml(), "label: Good", "lable: Good")),
            "bad.yaml: unknown key 'variants[0].lable'");
  EXPECT_EQ(parse_error(replaced(small_definition_yaml(), "bold_best:", "bold:")),
            "bad.yaml: unknown key 'tables[0].bold'");
}

TEST(Definition, DuplicateKeysAnywhereNameTheKey) {
  EXPECT_EQ(parse_error(replaced(small_definition_yaml(), "base_seed: 100\n",
                                 "base_seed: 100\nbase_seed: 7\n")),
            "bad.yaml: duplicate key 'base_seed' (line 6)");
  EXPECT_EQ(parse_error(replaced(small_definition_yaml(), "{verify.filter: false}",
                                 "{verify.filter: false, verify.filter: true}")),
            "bad.yaml: duplicate key 'variants[1].overrides.verify.filter' (line 10)");
  EXPECT_EQ(parse_error(replaced(small_definition_yaml(), "label: Good,", "label: Good, name: x,")),
            "bad.yaml: duplicate key 'variants[0].name' (line 7)");
}

TEST(Definition, ZeroTrialsNamesTheKey) {
  EXPECT_EQ(
      parse_error(replaced(small_definition_yaml(), "trials_per_task: 2", "trials_per_task: 0")),
      "bad.yaml: trials_per_task: must be between 1 and 10000, got 0");
  EXPECT_EQ(
      parse_error(replaced(small_definition_yaml(), "trials_per_task: 2", "trials_per_task: two")),
      "bad.yaml: trials_per_task: must be a whole number, got two");
}

TEST(Definition, BadOverridesNameTheKey) {
  EXPECT_EQ(
      parse_error(replaced(small_definition_yaml(), "verify.filter: false", "verify.filtr: false")),
      "bad.yaml: variants[1].overrides: unknown config key 'verify.filtr'");
  EXPECT_EQ(parse_error(
                replaced(small_definition_yaml(), "verify.filter: false", "verify.filter: maybe")),
            "bad.yaml: variants[1].overrides: config key 'verify.filter' takes a boolean (default "
            "true), got 'maybe'");
  EXPECT_EQ(parse_error(replaced(small_definition_yaml(), "{verify.filter: false}",
                                 "{verify: {filter: false}}")),
            "bad.yaml: variants[1].overrides.verify: write overrides as `section.key: value` "
            "pairs, not nested mappings");
}

TEST(Definition, OtherProblemsNameTheirKeys) {
  const std::string yaml = small_definition_yaml();
  EXPECT_EQ(parse_error(replaced(yaml, "[pouring, lifting]", "[pouring, juggling]")),
            "bad.yaml: tasks: unknown task 'juggling' (one of: pouring, lifting, delivery, "
            "sweeping)");
  EXPECT_EQ(parse_error(replaced(yaml, "[pouring, lifting]", "[pouring, pouring]")),
            "bad.yaml: tasks: task 'pouring' listed twice");
  EXPECT_EQ(parse_error(replaced(yaml, "name: bad\n", "name: good\n")),
            "bad.yaml: variants[1].name: variant 'good' defined twice");
  EXPECT_EQ(parse_error(replaced(yaml, "name: bad\n", "name: Bad Variant\n")),
            "bad.yaml: variants[1].name: 'Bad Variant' must be lower_snake_case ([a-z0-9_]+)");
  EXPECT_EQ(parse_error(replaced(yaml, "description: test definition\n", "perturb: extreme\n")),
            "bad.yaml: perturb: unknown perturbation level 'extreme' (one of: fixed, mild, "
            "moderate)");
  EXPECT_EQ(parse_error(replaced(yaml, "base_seed: 100", "base_seed: -1")),
            "bad.yaml: base_seed: must not be negative");
  EXPECT_EQ(parse_error("name: x\n"),
            "bad.yaml: missing key 'tasks'; missing key 'trials_per_task'; missing key 'variants'");
  EXPECT_EQ(parse_error("- a\n- b\n"),
            "bad.yaml: the definition must be a mapping of keys to values");
  EXPECT_EQ(parse_error("name: [unclosed\n").rfind("bad.yaml: not valid YAML (line ", 0), 0u);
}

TEST(Definition, TableProblemsNameTheirKeys) {
  const std::string yaml = small_definition_yaml();
  EXPECT_EQ(
      parse_error(replaced(yaml, "rows: variant, columns: task", "rows: variant, columns: method")),
      "bad.yaml: tables[0].columns: unknown axis 'method' (one of: variant, task, perturb, "
      "metric, failure)");
  EXPECT_EQ(
      parse_error(replaced(yaml, "rows: variant, columns: task", "rows: task, columns: task")),
      "bad.yaml: tables[0]: rows and columns are both 'task'");
  EXPECT_EQ(
      parse_error(replaced(yaml, "metrics: [candidates_drawn,", "metrics: [samples,")),
      "bad.yaml: tables[1].metrics: unknown metric 'samples' (one of: " + metric_names() + ")");
  EXPECT_EQ(parse_error(replaced(yaml,
                                 "\n     metrics: [candidates_drawn, pass_rate, "
                                 "reprojection_error_px, anchor_survival]",
                                 "")),
            "bad.yaml: tables[1]: missing key 'metrics' (the entries of the metric axis)");
  EXPECT_EQ(parse_error(replaced(yaml, "total_column: true, bold_best: true",
                                 "paper_values: {good: {sweeping: '80%'}}")),
            "bad.yaml: tables[0].paper_values.good.sweeping: no column has this id");
  EXPECT_EQ(parse_error(replaced(yaml, "rows: failure, columns: task, total_row: true",
                                 "rows: failure, columns: metric, metrics: [success]")),
            "bad.yaml: tables[2]: a failure axis shows counts; it cannot be combined with a "
            "metric axis");
}

TEST(Definition, SkippedChecksAcceptUnregisteredMethods) {
  const std::string yaml = replaced(small_definition_yaml(), "method: fake_bad", "method: later");
  const auto definition = parse_definition(yaml, "x", DefinitionChecks{nullptr, true});
  EXPECT_EQ(definition.variants[1].method, "later");
}

TEST(Definition, AxisLabels) {
  const MethodRegistry registry = fake_registry();
  const auto definition = testing::small_definition(registry);
  TableSpec table = definition.tables[0];
  EXPECT_EQ(axis_entry_label(definition, table, TableAxis::task, "delivery"), "Tool Delivery");
  EXPECT_EQ(axis_entry_label(definition, table, TableAxis::variant, "good"), "Good");
  EXPECT_EQ(axis_entry_label(definition, table, TableAxis::failure, "workspace_limit"),
            "Workspace limit");
  EXPECT_EQ(axis_entry_label(definition, table, TableAxis::metric, "pass_rate"), "Pass rate");
  EXPECT_EQ(axis_entry_label(definition, table, TableAxis::task, kTotalId), "All");
  table.labels["delivery"] = "Delivery";
  EXPECT_EQ(axis_entry_label(definition, table, TableAxis::task, "delivery"), "Delivery");
}

}  // namespace
}  // namespace gv2r::exp
