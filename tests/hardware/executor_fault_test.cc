// Faults during execution over the real backend: whatever fails while the arm may be moving
// (a garbled controller reply, an exception of any type from another device), the executor
// sends set_arm_stop, says whether it was acknowledged and gives the emergency-stop advice
// when it was not.

#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>

#include "hardware/execution/executor.hpp"
#include "realman_test_support.hpp"

namespace gv2r::hw {
namespace {

using realman::EmulatorFault;
using realman::testing::EmulatedRobot;
using realman::testing::fast_arm_options;
using realman::testing::fast_session;
using realman::testing::home;
using realman::testing::test_limits;

// A camera that serves blank frames, or throws `T` on the n-th capture.
class BlankCamera : public RgbdCamera {
 public:
  explicit BlankCamera(int throw_on_capture = -1) : throw_on_capture_(throw_on_capture) {}
  RgbdFrame capture() override {
    if (++captures_ == throw_on_capture_) throw std::logic_error("camera driver bug");
    return {0.0, cv::Mat::zeros(48, 64, CV_8UC3), cv::Mat::zeros(48, 64, CV_32F)};
  }
  core::Intrinsics intrinsics() const override { return {64, 48, 50.0, 50.0, 32.0, 24.0}; }
  core::Pose T_base_camera() const override { return core::Pose::Identity(); }

 private:
  int throw_on_capture_;
  int captures_ = 0;
};

// A feasible-looking plan near home: pre-grasp, grasp and a short trajectory.
core::Plan small_plan() {
  core::Plan plan;
  plan.feasible = true;
  core::ScoredGrasp grasp;
  grasp.q_pregrasp = home();
  grasp.q_pregrasp[0] = 0.05;
  grasp.q_grasp = grasp.q_pregrasp;
  grasp.q_grasp[1] = 0.1;
  plan.grasps.scored.push_back(grasp);
  plan.grasps.selected = 0;
  auto& trajectory = plan.trajectory.smoothed.trajectory;
  for (int k = 0; k <= 10; ++k) {
    trajectory.time_s.push_back(0.02 * k);
    Eigen::VectorXd q = grasp.q_grasp;
    q[2] = 0.002 * k;
    trajectory.q.push_back(q);
  }
  return plan;
}

struct Fixture {
  EmulatedRobot robot;
  Backend backend;
  explicit Fixture(int camera_throws_on = -1) {
    auto session = std::make_shared<realman::RmSession>(fast_session(robot.emulator.port(), true));
    backend.arm = std::make_unique<realman::RealManArm>(
        session, realman::SafetyGuard(test_limits()), fast_arm_options());
    backend.gripper = std::make_unique<realman::RealManGripper>(session);
    backend.camera = std::make_unique<BlankCamera>(camera_throws_on);
  }
  ExecutionResult execute() {
    static const auto chain =
        core::KinematicChain::from_urdf_file(core::KinematicChain::default_urdf_path());
    ExecutionOptions options;
    options.descent_duration_s = 0.5;
    return execute_plan(backend, chain, small_plan(), {}, cv::Mat(), options, nullptr);
  }
  // Index of the first set_arm_stop the emulator received, and that no motion followed it.
  void expect_stopped_and_still() const {
    const auto names = robot.names();
    const auto stop = std::find(names.begin(), names.end(), "set_arm_stop");
    ASSERT_NE(stop, names.end()) << "no set_arm_stop reached the controller";
    for (auto it = stop; it != names.end(); ++it)
      EXPECT_FALSE(realman::is_motion_command(*it)) << *it << " after set_arm_stop";
  }
};

TEST(ExecutorFault, AnOutOfRangeNumberInAJointStateStopsTheArm) {
  Fixture f;
  // gripper release, movej, then the third streamed target gets a joint of 1e999.
  f.robot.emulator.set_fault(
      {EmulatorFault::raw_reply, 4, 0, true,
       R"({"state":"joint_state","joint":[1e999,0,0,0,0,0,0],"arm_err":0})"});
  const ExecutionResult result = f.execute();
  EXPECT_FALSE(result.completed);
  ASSERT_EQ(result.failure, core::TrialFailure::error);
  EXPECT_NE(result.failure_detail.find("number overflow"), std::string::npos)
      << result.failure_detail;
  ASSERT_TRUE(result.stop.has_value());
  EXPECT_TRUE(result.stop->acknowledged) << result.stop->description;
  EXPECT_NE(result.failure_detail.find("set_arm_stop acknowledged"), std::string::npos);
  f.expect_stopped_and_still();
}

TEST(ExecutorFault, AnyExceptionTypeStopsTheArm) {
  Fixture f(/*camera_throws_on=*/2);  // a std::logic_error from the camera mid-descent
  const ExecutionResult result = f.execute();
  ASSERT_EQ(result.failure, core::TrialFailure::error);
  EXPECT_NE(result.failure_detail.find("camera driver bug"), std::string::npos)
      << result.failure_detail;
  ASSERT_TRUE(result.stop.has_value());
  EXPECT_TRUE(result.stop->acknowledged);
  EXPECT_TRUE(f.robot.emulator.wait_for_command("set_arm_stop", 1.0));
  f.expect_stopped_and_still();
  EXPECT_EQ(f.robot.arm.commands().back().kind, "stop");
}

TEST(ExecutorFault, AnUnacknowledgedStopGivesTheEmergencyStopAdvice) {
  Fixture f;
  f.robot.emulator.set_fault({EmulatorFault::stop_answering, 4});
  const ExecutionResult result = f.execute();
  ASSERT_EQ(result.failure, core::TrialFailure::error);
  ASSERT_TRUE(result.stop.has_value());
  EXPECT_FALSE(result.stop->acknowledged);
  EXPECT_NE(result.failure_detail.find("reply timeout"), std::string::npos)
      << result.failure_detail;
  EXPECT_NE(result.failure_detail.find(kEmergencyStopAdvice), std::string::npos)
      << result.failure_detail;
  EXPECT_TRUE(f.robot.emulator.wait_for_command("set_arm_stop", 1.0));
}

}  // namespace
}  // namespace gv2r::hw
