#include "experiments/table_builder.hpp"

#include <gtest/gtest.h>

#include "experiments/trial_plan.hpp"
#include "test_support.hpp"

namespace gv2r::exp {
namespace {

// The records the fake methods produce for every planned trial of `definition`.
std::vector<TrialRecord> fake_records(const ExperimentDefinition& definition) {
  std::vector<TrialRecord> records;
  for (const auto& trial : plan_trials(definition)) {
    TrialSpec spec;
    spec.variant = trial.id.variant;
    spec.method = trial.method;
    spec.task = trial.id.task;
    spec.perturb = trial.id.perturb;
    spec.trial_index = trial.id.trial_index;
    spec.seed = trial.seed;
    TrialRecord record = testing::fake_outcome(spec);
    record.variant = spec.variant;
    record.method = spec.method;
    record.task = spec.task;
    record.perturb = spec.perturb;
    record.trial_index = spec.trial_index;
    record.seed = spec.seed;
    records.push_back(record);
  }
  return records;
}

class TableBuilderTest : public ::testing::Test {
 protected:
  MethodRegistry registry = testing::fake_registry();
  ExperimentDefinition definition = testing::small_definition(registry);
  std::vector<TrialRecord> records = fake_records(definition);
};

TEST_F(TableBuilderTest, SuccessTableCountsPerVariantAndTask) {
  const BuiltTable table = build_table(definition, definition.tables[0], records);
  EXPECT_EQ(table.row_ids, (std::vector<std::string>{"good", "bad"}));
  EXPECT_EQ(table.column_ids, (std::vector<std::string>{"pouring", "lifting", "all"}));
  EXPECT_EQ(table.row_labels, (std::vector<std::string>{"Good", "bad"}));
  EXPECT_EQ(table.column_labels, (std::vector<std::string>{"Pouring", "Lifting", "All"}));
  EXPECT_EQ(table.trials_used, 8);
  EXPECT_EQ(table.trials_planned, 8);
  // good: pouring 2/2, lifting 1/2; bad: pouring 1/2, lifting 0/2 (see fake_outcome).
  const double expected[2][3] = {{2, 1, 3}, {1, 0, 1}};
  const int trials[3] = {2, 2, 4};
  for (int r = 0; r < 2; ++r)
    for (int c = 0; c < 3; ++c) {
      EXPECT_EQ(table.cells[r][c].value.count, expected[r][c]) << r << "," << c;
      EXPECT_EQ(table.cells[r][c].value.n, trials[c]);
    }
  // Best per column (ties are not bold; totals compete like the others).
  EXPECT_TRUE(table.cells[0][0].bold);
  EXPECT_FALSE(table.cells[1][0].bold);
  EXPECT_TRUE(table.cells[0][1].bold);
  EXPECT_TRUE(table.cells[0][2].bold);
}

TEST_F(TableBuilderTest, MetricColumnsPoolOverTasks) {
  const BuiltTable table = build_table(definition, definition.tables[1], records);
  ASSERT_EQ(table.column_ids.size(), 4u);
  const TableCell& survival = table.cells[1][3];
  EXPECT_EQ(survival.metric->id, "anchor_survival");
  EXPECT_EQ(survival.value.n, 4);
  EXPECT_DOUBLE_EQ(survival.value.value, 0.7);
  // pass rate of "good": 3 accepted over the candidates drawn (1 + seed % 3 per trial).
  double drawn = 0;
  for (const auto& r : records)
    if (r.variant == "good") drawn += r.candidates_drawn;
  EXPECT_DOUBLE_EQ(table.cells[0][1].value.value, 3.0 / drawn);
}

TEST_F(TableBuilderTest, FailureTableCountsOutcomes) {
  const BuiltTable table = build_table(definition, definition.tables[2], records);
  // not_run and error rows are hidden when no trial has them.
  EXPECT_EQ(table.row_ids, (std::vector<std::string>{"success", "no_accepted_candidate",
                                                     "keypoint_loss", "workspace_limit",
                                                     "grasp_failure", "task_not_achieved", "all"}));
  auto row = [&](const std::string& id) {
    return std::find(table.row_ids.begin(), table.row_ids.end(), id) - table.row_ids.begin();
  };
  EXPECT_EQ(table.cells[row("success")][0].value.count, 3);  // pouring: good 2 + bad 1
  EXPECT_EQ(table.cells[row("success")][1].value.count, 1);
  EXPECT_EQ(table.cells[row("no_accepted_candidate")][0].value.count, 1);
  EXPECT_EQ(table.cells[row("no_accepted_candidate")][1].value.count, 2);
  EXPECT_EQ(table.cells[row("workspace_limit")][1].value.count, 1);
  EXPECT_EQ(table.cells[row("all")][0].value.count, 4);
  EXPECT_EQ(table.cells[row("success")][0].value.n, 4);
  EXPECT_EQ(table.cells[row("success")][0].metric, nullptr);
}

TEST_F(TableBuilderTest, UnplannedRecordsAreIgnoredAndMissingOnesReported) {
  std::vector<TrialRecord> partial(records.begin(), records.begin() + 5);
  TrialRecord stray = records[0];
  stray.variant = "other";
  partial.push_back(stray);
  stray = records[0];
  stray.trial_index = 7;  // beyond trials_per_task
  partial.push_back(stray);
  const BuiltTable table = build_table(definition, definition.tables[0], partial);
  EXPECT_EQ(table.trials_used, 5);
  EXPECT_EQ(table.trials_planned, 8);
}

TEST(TableBuilder, RowHeaders) {
  EXPECT_EQ(row_header(TableAxis::variant), "Method");
  EXPECT_EQ(row_header(TableAxis::failure), "Outcome");
}

}  // namespace
}  // namespace gv2r::exp
