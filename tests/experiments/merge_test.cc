#include "experiments/merge.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include "core/common/error.hpp"
#include "experiments/runner.hpp"
#include "experiments/trials_csv.hpp"
#include "test_support.hpp"

namespace gv2r::exp {
namespace {

namespace fs = std::filesystem;

TrialRecord record(const std::string& variant, int index, bool success) {
  TrialRecord r;
  r.variant = variant;
  r.method = "fake_good";
  r.task = "pouring";
  r.perturb = "fixed";
  r.trial_index = index;
  r.success = success;
  r.failure = success ? core::TrialFailure::none : core::TrialFailure::grasp_failure;
  r.wall_time_s = index;
  return r;
}

TEST(Merge, IdenticalDuplicatesCollapse) {
  TrialRecord again = record("good", 0, true);
  again.wall_time_s = 42.0;  // timings may differ between reruns
  const auto combined =
      combine_trial_records({{"a", {record("good", 0, true), record("good", 1, false)}},
                             {"b", {again, record("bad", 0, true)}}});
  ASSERT_EQ(combined.size(), 3u);
  EXPECT_EQ(combined[0].wall_time_s, 0.0);  // the first one seen
  EXPECT_EQ(combined[2].variant, "bad");
}

TEST(Merge, ConflictingDuplicatesAreAnErrorNamingTrialAndColumn) {
  try {
    combine_trial_records({{"a/trials.csv", {record("good", 0, true)}},
                           {"b/trials.csv", {record("good", 0, false)}}});
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_STREQ(e.what(),
                 "trial good/pouring/fixed/0 differs between a/trials.csv and b/trials.csv "
                 "(column 'success': 'true' vs 'false')");
  }
}

class MergeRuns : public ::testing::Test {
 protected:
  MethodRegistry registry = testing::fake_registry();
  ExperimentDefinition definition = testing::small_definition(registry);
  std::ostringstream log;
  ChartOptions no_chart{"", 100, 100};

  fs::path run(const std::string& name, int shard, const ExperimentDefinition& def) {
    const fs::path dir = testing::fresh_dir(name);
    RunOptions options;
    options.out_dir = dir;
    options.shard = Shard{shard, 2};
    options.progress = ProgressStyle::none;
    options.log = &log;
    options.write_tables = false;
    run_experiment(def, registry, options);
    return dir;
  }
};

TEST_F(MergeRuns, IntoOneOfTheInputs) {
  const fs::path a = run("merge_into_a", 0, definition);
  const fs::path b = run("merge_into_b", 1, definition);
  const MergeSummary summary = merge_runs({a, b}, a, no_chart, log);
  EXPECT_EQ(summary.inputs, 2);
  EXPECT_EQ(summary.rows_read, 8);
  EXPECT_EQ(summary.rows_written, 8);
  EXPECT_EQ(summary.planned, 8);
  EXPECT_EQ(read_trials_csv(a / "trials.csv").records.size(), 8u);
  EXPECT_TRUE(fs::exists(a / "success.md"));
  // Merging again changes nothing.
  const std::string once = testing::read_text(a / "trials.csv");
  merge_runs({a, b}, a, no_chart, log);
  EXPECT_EQ(testing::read_text(a / "trials.csv"), once);
}

TEST_F(MergeRuns, DifferentDefinitionsAreRefused) {
  const fs::path a = run("merge_def_a", 0, definition);
  ExperimentDefinition other = definition;
  other.base_seed = 1;
  const fs::path b = run("merge_def_b", 1, other);
  try {
    merge_runs({a, b}, testing::fresh_dir("merge_def_out"), no_chart, log);
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind((b / "definition.yaml").string() + ": differs from ", 0),
              0u)
        << e.what();
  }
  EXPECT_THROW(merge_runs({a, testing::fresh_dir("merge_empty")}, a, no_chart, log),
               core::InputError);
  EXPECT_THROW(merge_runs({}, a, no_chart, log), core::InputError);
}

}  // namespace
}  // namespace gv2r::exp
