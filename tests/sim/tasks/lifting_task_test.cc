#include "sim/tasks/lifting_task.hpp"

#include <gtest/gtest.h>

#include "tests/sim/task_test_support.hpp"

namespace gv2r::sim {
namespace {

using namespace gv2r::sim::testing;

class LiftingSolved : public ::testing::TestWithParam<LevelSeed> {};

TEST_P(LiftingSolved, ByTheScriptedKnobGraspAndLift) {
  const TaskOutcome outcome = run_scripted("lifting", GetParam().level, GetParam().seed);
  EXPECT_TRUE(outcome.success) << outcome.summary;
}

INSTANTIATE_TEST_SUITE_P(EveryLevel, LiftingSolved,
                         ::testing::Values(LevelSeed{LayoutLevel::kFixed, 1},
                                           LevelSeed{LayoutLevel::kMild, 2},
                                           LevelSeed{LayoutLevel::kModerate, 3}),
                         level_seed_name);

TEST(LiftingTask, FailsWhenNothingHappensOrTheLidIsDropped) {
  const TaskOutcome idle = run_idle("lifting", 4);
  EXPECT_FALSE(idle.success) << idle.summary;
  const TaskOutcome dropped = run_scripted("lifting", LayoutLevel::kModerate, 5, true);
  EXPECT_FALSE(dropped.success) << dropped.summary;
}

// The check needs the height for the whole hold time: 0.8 s high is not enough, 1.1 s is.
TEST(LiftingTask, NeedsTheLidHighForTheHoldTime) {
  for (const double held_s : {0.8, 1.1}) {
    Twin twin(test_options("lifting"));
    const core::Pose T_start = twin.object_pose("lid");
    core::Pose T_high = T_start;
    T_high.translation().z() += 0.09;
    const int periods = static_cast<int>(held_s / 0.01);
    for (int i = 0; i < periods; ++i) {
      twin.set_object_pose("lid", T_high);  // held up kinematically
      twin.advance(0.01);
    }
    twin.set_object_pose("lid", T_start);
    twin.advance(0.2);
    EXPECT_EQ(twin.task_outcome().success, held_s > 1.0) << twin.task_outcome().summary;
  }
}

TEST(LiftingTask, SceneHasTheLidPartsOnThePot) {
  Twin twin(test_options("lifting", LayoutLevel::kModerate, 6));
  EXPECT_EQ(twin.task().scene().manipulated_object, "lid");
  const core::Pose T_pot = twin.object_pose("pot"), T_lid = twin.object_pose("lid");
  EXPECT_NEAR(T_lid.translation().z() - T_pot.translation().z(), LiftingGeometry::kPotHeight, 2e-3);
  EXPECT_LT((T_lid.translation() - T_pot.translation()).head<2>().norm(), 3e-3);
  for (const auto& object : twin.task().scene().objects) {
    if (object.name == "lid") {
      EXPECT_EQ(object.part_names(), (std::vector<std::string>{"lid", "knob"}));
    }
  }
  expect_objects_in_the_workspace(twin);
}

}  // namespace
}  // namespace gv2r::sim
