#include "sim/replay/replay.hpp"

#include <gtest/gtest.h>

#include <opencv2/videoio.hpp>

#include "core/common/error.hpp"
#include "sim/tasks/lifting_task.hpp"
#include "tests/sim/scripted_tasks.hpp"
#include "tests/sim/twin_fixture.hpp"

namespace gv2r::sim {
namespace {

using namespace gv2r::sim::testing;

// A lifting trajectory planned offline with IK (no physics): open at the pregrasp above the
// knob, descend, close, lift 13 cm, hold.
JointTrajectory plan_lifting(Twin& twin) {
  using G = LiftingGeometry;
  TwinIk ik(twin);
  const core::Pose T_lid = twin.object_pose("lid");
  const double yaw = yaw_of(T_lid) + M_PI;
  const Eigen::Vector3d knob = T_lid.translation() + Eigen::Vector3d(0, 0, G::kLidThickness + 0.02);
  JointTrajectory trajectory;
  Eigen::VectorXd q =
      ik.solve_or_fail(top_down(knob + Eigen::Vector3d(0, 0, 0.08), yaw), twin.arm_position());
  trajectory.points.push_back({0.0, q, GripperAction::kOpen, std::nullopt});
  double t = 0.0;
  auto line = [&](const Eigen::Vector3d& to, double duration) {
    const Eigen::Vector3d from = ik.fk(q).translation();
    for (int k = 1; k <= 10; ++k) {
      const double s = k / 10.0;
      q = ik.solve_or_fail(top_down(from + (to - from) * (3 * s * s - 2 * s * s * s), yaw), q);
      t += duration / 10.0;
      trajectory.points.push_back({t, q, GripperAction::kNone, std::nullopt});
    }
  };
  line(knob, 1.2);
  t += 0.1;
  trajectory.points.push_back({t, q, GripperAction::kClose, 15.0});
  t += 0.7;
  trajectory.points.push_back({t, q, GripperAction::kNone, std::nullopt});
  line(knob + Eigen::Vector3d(0, 0, 0.13), 2.0);
  t += 1.5;
  trajectory.points.push_back({t, q, GripperAction::kNone, std::nullopt});
  return trajectory;
}

TEST(Replay, ExecutesAPlannedTrajectoryFromItsFileAndRecordsTheView) {
  const auto dir = fresh_output_dir("replay_lifting");
  ReplayOptions options;
  {
    Twin planner(test_options("lifting", LayoutLevel::kMild, 2));
    write_joint_trajectory(dir / "joints.json", plan_lifting(planner), planner.robot());
  }
  Twin twin(test_options("lifting", LayoutLevel::kMild, 2));
  const JointTrajectory trajectory = read_joint_trajectory(dir / "joints.json", twin.robot());
  const ReplayResult result =
      replay_joint_trajectory(twin, trajectory, options, dir / "replay.mp4");
  EXPECT_TRUE(result.outcome.success) << result.outcome.summary;
  EXPECT_LT(result.max_tracking_error_rad, 0.01);
  EXPECT_GT(result.sim_time_s, trajectory.duration_s() + options.settle_s);
  cv::VideoCapture video((dir / "replay.mp4").string());
  ASSERT_TRUE(video.isOpened());
  EXPECT_EQ(static_cast<int>(video.get(cv::CAP_PROP_FRAME_WIDTH)), 160);
  const int frames = static_cast<int>(video.get(cv::CAP_PROP_FRAME_COUNT));
  EXPECT_EQ(frames, result.video_frames);
  EXPECT_NEAR(frames, result.sim_time_s * options.video_fps, 2.0);
  const nlohmann::json json = replay_result_json(result, twin, trajectory, "replay.mp4");
  EXPECT_EQ(json["task"], "lifting");
  EXPECT_EQ(json["perturb"], "mild");
  EXPECT_EQ(json["success"], true);
  EXPECT_EQ(json["video"], "replay.mp4");
}

TEST(Replay, HoldingStillDoesNotSolveTheTask) {
  Twin twin(test_options("sweeping"));
  JointTrajectory still;
  still.points.push_back({0.0, twin.arm_position(), GripperAction::kNone, std::nullopt});
  still.points.push_back({1.0, twin.arm_position(), GripperAction::kClose, std::nullopt});
  const ReplayResult result = replay_joint_trajectory(twin, still, ReplayOptions{}, {});
  EXPECT_FALSE(result.outcome.success);
  EXPECT_EQ(result.video_frames, 0);
  EXPECT_LT(twin.gripper_width_m(), 0.003);  // the close command was issued
}

TEST(Replay, ReadsItsOptionsFromTheConfig) {
  core::Config config;
  EXPECT_DOUBLE_EQ(ReplayOptions::from_config(config).video_fps, 20.0);
  config.set("sim.replay.start_speed_fraction=1.5");
  EXPECT_THROW(ReplayOptions::from_config(config), core::InputError);
}

}  // namespace
}  // namespace gv2r::sim
