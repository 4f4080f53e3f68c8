#include "sim/replay/joint_trajectory.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "core/common/error.hpp"
#include "tests/sim/twin_fixture.hpp"

namespace gv2r::sim {
namespace {

const RobotDescription& robot() {
  static const RobotDescription description = read_robot_description(default_robot_urdf());
  return description;
}

std::filesystem::path write(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::path(GV2R_TEST_OUTPUT_DIR) / "trajectories";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / name) << text;
  return dir / name;
}

std::string error_of(const std::string& text) {
  const auto path = write("bad.json", text);
  try {
    read_joint_trajectory(path, robot());
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}

const std::string kQ = "[0, 0.05, 0, 1.4, 0, 1.7, 0]";

TEST(JointTrajectory, ReadsPointsGripperCommandsAndSamplesLinearly) {
  const auto path = write(
      "ok.json",
      R"({"joint_names": ["joint_1","joint_2","joint_3","joint_4","joint_5","joint_6","joint_7"],
    "points": [{"t": 0, "q": )" +
          kQ + R"(, "gripper": "open"},
               {"t": 1.0, "q": [0.5, 0.05, 0, 1.4, 0, 1.7, 0]},
               {"t": 2.0, "q": [0.5, 0.05, 0, 1.4, 0, 1.7, 0], "gripper": "close", "force_n": 12}]})");
  const JointTrajectory trajectory = read_joint_trajectory(path, robot());
  ASSERT_EQ(trajectory.points.size(), 3u);
  EXPECT_EQ(trajectory.points[0].gripper, GripperAction::kOpen);
  EXPECT_EQ(trajectory.points[1].gripper, GripperAction::kNone);
  EXPECT_EQ(trajectory.points[2].gripper, GripperAction::kClose);
  EXPECT_DOUBLE_EQ(*trajectory.points[2].force_n, 12.0);
  EXPECT_DOUBLE_EQ(trajectory.duration_s(), 2.0);
  EXPECT_NEAR(trajectory.sample(0.5)(0), 0.25, 1e-12);
  EXPECT_NEAR(trajectory.sample(5.0)(0), 0.5, 1e-12);

  const auto copy = std::filesystem::path(GV2R_TEST_OUTPUT_DIR) / "trajectories" / "copy.json";
  write_joint_trajectory(copy, trajectory, robot());
  const JointTrajectory again = read_joint_trajectory(copy, robot());
  ASSERT_EQ(again.points.size(), 3u);
  EXPECT_EQ(again.points[2].q_rad, trajectory.points[2].q_rad);
  EXPECT_EQ(again.points[2].gripper, GripperAction::kClose);
}

TEST(JointTrajectory, ReadsPlanJsonAndTheEarlierTimeAndQArrays) {
  const std::string names =
      R"(["joint_1","joint_2","joint_3","joint_4","joint_5","joint_6","joint_7"])";
  const auto plan = write("plan.json", R"({"feasible": true, "joint_names": )" + names +
                                           R"(, "joint_trajectory": {"points": [{"t": 0, "q": )" +
                                           kQ + R"(}, {"t": 1.0, "q": )" + kQ + "}]}}");
  EXPECT_EQ(read_joint_trajectory(plan, robot()).points.size(), 2u);
  const auto old = write("old.json", R"({"joint_trajectory": {"time_s": [0, 0.5, 1.0], "q": [)" +
                                         kQ + "," + kQ + "," + kQ + "]}}");
  const JointTrajectory trajectory = read_joint_trajectory(old, robot());
  ASSERT_EQ(trajectory.points.size(), 3u);
  EXPECT_DOUBLE_EQ(trajectory.points[1].t_s, 0.5);
  EXPECT_NE(error_of(R"({"feasible": false, "failure": "no_grasp", "joint_trajectory": {}})")
                .find("bad.json: the plan is not feasible (failure: no_grasp)"),
            std::string::npos);
}

TEST(JointTrajectory, ReportsEveryProblemWithItsField) {
  EXPECT_NE(error_of("[1, 2]").find("bad.json: expected a JSON object"), std::string::npos);
  EXPECT_NE(error_of("{}").find("points: missing or empty array"), std::string::npos);
  EXPECT_NE(error_of(R"({"points": [{"t": 0, "q": [1, 2]}]})")
                .find("points[0].q: expected an array of 7"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"points": [{"t": 0, "q": )" + kQ + R"(}, {"t": 0, "q": )" + kQ + "}]}")
                .find("points[1].t: must be greater than the previous point's t"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"points": [{"t": 0, "q": [0, 2.5, 0, 1.4, 0, 1.7, 0]}]})")
                .find("points[0].q[1]: joint_2 = 2.5 rad is outside [-2.269, 2.269]"),
            std::string::npos);
  EXPECT_NE(
      error_of(R"({"points": [{"t": 0, "q": )" + kQ +
               R"(}, {"t": 0.1, "q": [1, 0.05, 0, 1.4, 0, 1.7, 0]}]})")
          .find("points[1].q[0]: joint_1 moves at 10 rad/s from the previous point (limit 3.14)"),
      std::string::npos);
  EXPECT_NE(error_of(R"({"points": [{"t": 0, "q": )" + kQ + R"(, "gripper": "squeeze"}]})")
                .find("points[0].gripper: must be \"open\" or \"close\""),
            std::string::npos);
  EXPECT_NE(error_of(R"({"points": [{"t": 0, "q": )" + kQ + R"(, "force_n": 5}]})")
                .find("points[0].force_n: only allowed with \"gripper\": \"close\""),
            std::string::npos);
  EXPECT_NE(error_of(R"({"joint_names": ["a"], "points": [{"t": 0, "q": )" + kQ + "}]}")
                .find("joint_names: must be [joint_1, "),
            std::string::npos);
  // Several problems in one line.
  const std::string several =
      error_of(R"({"points": [{"t": -1, "q": [0, 9, 0, 1.4, 0, 1.7, 0]}]})");
  EXPECT_NE(several.find("points[0].t: must not be negative; points[0].q[1]"), std::string::npos);
  EXPECT_EQ(several.find('\n'), std::string::npos);
  EXPECT_NE(error_of("{").find("bad.json"), std::string::npos);
}

}  // namespace
}  // namespace gv2r::sim
