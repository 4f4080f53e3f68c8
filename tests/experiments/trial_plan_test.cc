#include "experiments/trial_plan.hpp"

#include <gtest/gtest.h>

#include <set>

#include "test_support.hpp"

namespace gv2r::exp {
namespace {

TEST(TrialPlan, KeyMajorOrderWithVariantsAdjacent) {
  const MethodRegistry registry = testing::fake_registry();
  const auto definition = testing::small_definition(registry);
  const auto plan = plan_trials(definition);
  ASSERT_EQ(plan.size(), 8u);
  EXPECT_EQ(plan[0].id, (TrialId{"good", "pouring", "fixed", 0}));
  EXPECT_EQ(plan[1].id, (TrialId{"bad", "pouring", "fixed", 0}));
  EXPECT_EQ(plan[2].id, (TrialId{"good", "pouring", "fixed", 1}));
  EXPECT_EQ(plan[7].id, (TrialId{"bad", "lifting", "fixed", 1}));
  // Variants of a trial share its seed and key.
  EXPECT_EQ(plan[0].seed, plan[1].seed);
  EXPECT_EQ(plan[0].trial_key, plan[1].trial_key);
  EXPECT_EQ(plan[0].seed, 100u);
  EXPECT_EQ(plan[4].seed, 10100u);
  EXPECT_EQ(plan[1].method, "fake_bad");
}

TEST(TrialPlan, ShardsAreDisjointAndCoverThePlan) {
  const MethodRegistry registry = testing::fake_registry();
  auto definition = testing::small_definition(registry);
  definition.trials_per_task = 5;
  const auto all = plan_trials(definition);
  std::set<TrialId> covered;
  for (int i = 0; i < 3; ++i) {
    for (const auto& trial : plan_trials(definition, Shard{i, 3})) {
      EXPECT_TRUE(covered.insert(trial.id).second) << trial.id.to_string();
      EXPECT_EQ(trial.key_number % 3, i);
    }
  }
  EXPECT_EQ(covered.size(), all.size());
}

TEST(TrialPlan, IsPlannedAndSorting) {
  const MethodRegistry registry = testing::fake_registry();
  const auto definition = testing::small_definition(registry);
  EXPECT_TRUE(is_planned(definition, {"bad", "lifting", "fixed", 1}));
  EXPECT_FALSE(is_planned(definition, {"bad", "lifting", "fixed", 2}));
  EXPECT_FALSE(is_planned(definition, {"bad", "sweeping", "fixed", 0}));
  EXPECT_FALSE(is_planned(definition, {"bad", "lifting", "mild", 0}));
  EXPECT_FALSE(is_planned(definition, {"other", "lifting", "fixed", 0}));

  std::vector<TrialRecord> records(4);
  records[0].variant = "zzz";  // not in the definition: last
  records[1].variant = "bad";
  records[1].task = "pouring";
  records[2].variant = "good";
  records[2].task = "lifting";
  records[3].variant = "good";
  records[3].task = "pouring";
  records[3].trial_index = 1;
  sort_in_definition_order(definition, records);
  EXPECT_EQ(records[0].variant + records[0].task, "goodpouring");
  EXPECT_EQ(records[1].variant + records[1].task, "goodlifting");
  EXPECT_EQ(records[2].variant, "bad");
  EXPECT_EQ(records[3].variant, "zzz");
}

}  // namespace
}  // namespace gv2r::exp
