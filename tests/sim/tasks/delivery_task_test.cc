#include "sim/tasks/delivery_task.hpp"

#include <gtest/gtest.h>

#include "tests/sim/task_test_support.hpp"

namespace gv2r::sim {
namespace {

using namespace gv2r::sim::testing;
using G = DeliveryGeometry;

class DeliverySolved : public ::testing::TestWithParam<LevelSeed> {};

TEST_P(DeliverySolved, ByTheScriptedCarryAndPlace) {
  const TaskOutcome outcome = run_scripted("delivery", GetParam().level, GetParam().seed);
  EXPECT_TRUE(outcome.success) << outcome.summary;
}

INSTANTIATE_TEST_SUITE_P(EveryLevel, DeliverySolved,
                         ::testing::Values(LevelSeed{LayoutLevel::kFixed, 1},
                                           LevelSeed{LayoutLevel::kMild, 2},
                                           LevelSeed{LayoutLevel::kModerate, 3}),
                         level_seed_name);

TEST(DeliveryTask, FailsWhenNothingHappensOrTheToolIsDropped) {
  const TaskOutcome idle = run_idle("delivery", 4);
  EXPECT_FALSE(idle.success) << idle.summary;
  const TaskOutcome dropped = run_scripted("delivery", LayoutLevel::kModerate, 5, true);
  EXPECT_FALSE(dropped.success) << dropped.summary;
}

// Placing the tool kinematically: centred and aligned succeeds; 6 cm off or turned 30 deg
// fails (the stated limits are 4 cm and 20 deg).
TEST(DeliveryTask, ChecksDistanceAndAngleOfTheHead) {
  struct Case {
    double offset_m, turn_rad;
    bool success;
  };
  for (const Case c : {Case{0.0, 0.0, true}, Case{0.02, 0.2, true}, Case{0.06, 0.0, false},
                       Case{0.0, 0.52, false}}) {
    Twin twin(test_options("delivery"));
    const core::Pose T_tray = twin.object_pose("tray");
    const double yaw = testing::yaw_of(T_tray) + M_PI + c.turn_rad;  // handle towards the robot
    core::Pose T_tool = core::Pose::Identity();
    T_tool.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const Eigen::Vector3d head = T_tray * Eigen::Vector3d(c.offset_m, 0, 0);
    T_tool.translation() = head - T_tool.linear() * Eigen::Vector3d(G::kHeadCentreX, 0, 0) +
                           Eigen::Vector3d(0, 0, G::kTrayThickness + 0.002);
    twin.set_object_pose("spatula", T_tool);
    twin.advance(1.0);
    const TaskOutcome outcome = twin.task_outcome();
    EXPECT_EQ(outcome.success, c.success) << outcome.summary;
  }
}

TEST(DeliveryTask, SceneHasTheToolPartsAndTheTray) {
  Twin twin(test_options("delivery", LayoutLevel::kModerate, 6));
  EXPECT_EQ(twin.task().scene().manipulated_object, "spatula");
  EXPECT_EQ(twin.task().scene().objects.front().part_names(),
            (std::vector<std::string>{"handle", "head"}));
  expect_objects_in_the_workspace(twin);
}

}  // namespace
}  // namespace gv2r::sim
