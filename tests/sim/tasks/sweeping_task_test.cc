#include "sim/tasks/sweeping_task.hpp"

#include <gtest/gtest.h>

#include "sim/model/mujoco_state.hpp"
#include "tests/sim/task_test_support.hpp"

namespace gv2r::sim {
namespace {

using namespace gv2r::sim::testing;
using G = SweepingGeometry;

class SweepingSolved : public ::testing::TestWithParam<LevelSeed> {};

TEST_P(SweepingSolved, ByTheScriptedPush) {
  const TaskOutcome outcome = run_scripted("sweeping", GetParam().level, GetParam().seed);
  EXPECT_TRUE(outcome.success) << outcome.summary;
}

INSTANTIATE_TEST_SUITE_P(EveryLevel, SweepingSolved,
                         ::testing::Values(LevelSeed{LayoutLevel::kFixed, 1},
                                           LevelSeed{LayoutLevel::kMild, 2},
                                           LevelSeed{LayoutLevel::kModerate, 3}),
                         level_seed_name);

TEST(SweepingTask, FailsWhenNothingHappensOrTheBrushIsDropped) {
  const TaskOutcome idle = run_idle("sweeping", 4);
  EXPECT_FALSE(idle.success) << idle.summary;
  const TaskOutcome dropped = run_scripted("sweeping", LayoutLevel::kModerate, 5, true);
  EXPECT_FALSE(dropped.success) << dropped.summary;
}

TEST(SweepingTask, ChecksThatTheBlockIsInsideTheZone) {
  for (const double offset : {0.0, 0.04, 0.07}) {
    Twin twin(test_options("sweeping"));
    const core::Pose T_zone = geom_pose(twin.data(), require_id(twin.model(), mjOBJ_GEOM, "zone"));
    core::Pose T_block = T_zone;
    T_block.translation() = T_zone * Eigen::Vector3d(offset, 0, 0);
    T_block.translation().z() = G::kBlockHalfSize + 0.001;
    twin.set_object_pose("block", T_block);
    twin.advance(0.5);
    EXPECT_EQ(twin.task_outcome().success, offset < G::kZoneHalfSize)
        << twin.task_outcome().summary;
  }
}

TEST(SweepingTask, SceneHasTheBrushPartsAndAZoneThatIsNeverTouched) {
  Twin twin(test_options("sweeping", LayoutLevel::kModerate, 6));
  EXPECT_EQ(twin.task().scene().manipulated_object, "brush");
  EXPECT_EQ(twin.task().scene().objects.front().part_names(),
            (std::vector<std::string>{"handle", "head"}));
  const int zone = require_id(twin.model(), mjOBJ_GEOM, "zone");
  EXPECT_EQ(twin.model()->geom_contype[zone], 0);
  EXPECT_EQ(twin.model()->geom_conaffinity[zone], 0);
  expect_objects_in_the_workspace(twin);
}

}  // namespace
}  // namespace gv2r::sim
