#include "sim/twin/twin.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <thread>

#include "core/common/error.hpp"
#include "sim/model/mujoco_state.hpp"
#include "sim/tasks/sweeping_task.hpp"
#include "tests/sim/scripted_support.hpp"
#include "tests/sim/twin_fixture.hpp"

namespace gv2r::sim {
namespace {

using testing::test_options;

TEST(Twin, StartsAtHomeWithObjectsAtRest) {
  Twin twin(test_options("delivery"));
  EXPECT_DOUBLE_EQ(twin.time_s(), 0.0);
  const Eigen::VectorXd home =
      Eigen::Map<const Eigen::VectorXd>(twin.options().arm.home_rad.data(), 7);
  EXPECT_LT((twin.arm_position() - home).cwiseAbs().maxCoeff(), 1e-3);
  EXPECT_NEAR(twin.gripper_width_m(), twin.robot().gripper.max_opening_m, 1e-3);
  for (const auto& name : twin.object_names())
    EXPECT_LT(
        free_body_speed(twin.model(), twin.data(), require_id(twin.model(), mjOBJ_BODY, name)),
        1e-3)
        << name;
}

TEST(Twin, SameSeedSameSceneOtherSeedOtherScene) {
  Twin a(test_options("pouring", LayoutLevel::kModerate, 7));
  Twin b(test_options("pouring", LayoutLevel::kModerate, 7));
  Twin c(test_options("pouring", LayoutLevel::kModerate, 8));
  EXPECT_EQ(a.object_pose("cup").matrix(), b.object_pose("cup").matrix());
  EXPECT_GT((a.object_pose("cup").translation() - c.object_pose("cup").translation()).norm(), 1e-3);
  EXPECT_EQ(cv::norm(a.render().rgb, b.render().rgb, cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(a.render().rgb, c.render().rgb, cv::NORM_INF), 0.0);
}

// The arm follows a streamed trajectory: raised-cosine excursions of all joints at once with
// peak joint speeds of 1.2 rad/s (the pipeline streams slower) stay within 5 mrad of each
// target at the end of every stream period, and within 2 mrad at half that speed.
TEST(Twin, ArmTracksAStreamedTrajectory) {
  Twin twin(test_options("lifting"));
  const Eigen::VectorXd home = twin.arm_position();
  Eigen::VectorXd amplitude(7);
  amplitude << 0.3, 0.25, 0.4, 0.3, 0.5, 0.4, 0.6;
  // Peak speed of A (1 - cos(2 pi t / T)) / 2 is pi A / T.
  auto excursions = [&](double peak_speed_rad_s, int cycles) {
    const double cycle_s = M_PI * amplitude.maxCoeff() / peak_speed_rad_s;
    const double dt = twin.options().arm.stream_period_s;
    const int steps = static_cast<int>(std::lround(cycles * cycle_s / dt));
    double worst = 0.0;
    for (int k = 1; k <= steps; ++k) {
      const double phase = 2.0 * M_PI * cycles * k / steps;
      const Eigen::VectorXd q = home + amplitude * (0.5 * (1.0 - std::cos(phase)));
      twin.stream_arm_target(q);
      worst = std::max(worst, (twin.arm_position() - q).cwiseAbs().maxCoeff());
    }
    return worst;
  };
  const double fast = excursions(1.2, 2);
  const double slow = excursions(0.6, 1);
  RecordProperty("tracking_error_fast_rad", std::to_string(fast));
  RecordProperty("tracking_error_slow_rad", std::to_string(slow));
  EXPECT_LT(fast, 5e-3);
  EXPECT_LT(slow, 2e-3);
}

TEST(Twin, BlockingMovesReachTheirTargetAndRefuseBadOnes) {
  Twin twin(test_options("lifting"));
  Eigen::VectorXd target = twin.arm_position();
  target(0) += 0.8;
  target(6) -= 1.5;
  const double t0 = twin.time_s();
  twin.move_arm_to(target, 0.5);
  EXPECT_LT((twin.arm_position() - target).cwiseAbs().maxCoeff(), 5e-3);
  // 1.875 * 1.5 rad / (0.5 * 3.14 rad/s) = 1.79 s at least.
  EXPECT_GT(twin.time_s() - t0, 1.79);
  Eigen::VectorXd outside = target;
  outside(1) = 2.5;  // beyond joint_2's 2.2689 rad
  EXPECT_THROW(twin.move_arm_to(outside, 0.5), std::runtime_error);
  EXPECT_THROW(twin.move_arm_to(target, 0.0), std::runtime_error);
  EXPECT_THROW(twin.move_arm_to(Eigen::VectorXd::Zero(6), 0.5), std::runtime_error);
  Eigen::VectorXd jump = target;
  jump(2) += 0.3;  // more than 10 deg in one period
  EXPECT_THROW(twin.stream_arm_target(jump), std::runtime_error);
}

TEST(Twin, GripperClosesOnAnObjectAndReportsIt) {
  Twin twin(test_options("lifting"));
  twin.close_gripper(10.0);  // nothing between the fingers
  EXPECT_LT(twin.gripper_width_m(), 0.003);
  EXPECT_FALSE(twin.gripper_holding());
  twin.open_gripper();
  EXPECT_NEAR(twin.gripper_width_m(), 0.08, 1e-3);
  EXPECT_FALSE(twin.gripper_holding());
}

// Friction only: a 0.3 kg block is grasped from above, lifted and carried through fast
// translations and a rotation; it must stay in the hand (relative drift below 1 cm).
TEST(Twin, GripperHoldsAThreeHundredGramObjectWhileTheArmMoves) {
  using G = SweepingGeometry;
  Twin twin(test_options("sweeping"));
  twin.set_object_mass("block", 0.3);
  EXPECT_NEAR(twin.model()->body_mass[require_id(twin.model(), mjOBJ_BODY, "block")], 0.3, 1e-12);
  testing::TwinIk ik(twin);
  testing::CartesianStreamer arm(twin, ik);
  const core::Pose T_block = twin.object_pose("block");
  const Eigen::Vector3d grasp =
      T_block.translation() + Eigen::Vector3d(0, 0, G::kBlockHalfSize + 0.008);
  const double yaw = std::atan2(T_block.linear()(1, 0), T_block.linear()(0, 0)) + M_PI;
  arm.move_joints_to_pose(testing::top_down(grasp + Eigen::Vector3d(0, 0, 0.08), yaw), 2.0);
  arm.move_to(testing::top_down(grasp, yaw), 1.0);
  twin.close_gripper(20.0);
  ASSERT_TRUE(twin.gripper_holding());
  const core::Pose T_tcp_block_0 = twin.T_base_tcp().inverse() * twin.object_pose("block");
  double worst_drift = 0.0;
  auto drift = [&] {
    const core::Pose T = twin.T_base_tcp().inverse() * twin.object_pose("block");
    worst_drift = std::max(worst_drift, (T.translation() - T_tcp_block_0.translation()).norm());
  };
  const Eigen::Vector3d up = grasp + Eigen::Vector3d(0, 0, 0.18);
  // ~0.3 m/s peak: the pipeline's execution speeds are below this.
  arm.move_to(testing::top_down(up, yaw), 1.0);
  drift();
  arm.move_to(testing::top_down(up + Eigen::Vector3d(0.0, 0.25, 0.0), yaw), 1.5);
  drift();
  arm.move_to(testing::top_down(up + Eigen::Vector3d(0.0, 0.25, 0.0), yaw + 1.0), 1.0);
  drift();
  arm.move_to(testing::top_down(up, yaw), 1.5);
  arm.hold(0.5);
  drift();
  EXPECT_TRUE(twin.gripper_holding());
  EXPECT_GT(twin.object_pose("block").translation().z(), 0.15);
  RecordProperty("hold_drift_m", std::to_string(worst_drift));
  EXPECT_LT(worst_drift, 0.01);
}

TEST(Twin, ObjectsCanBePlacedKinematicallyForRendering) {
  Twin twin(test_options("pouring"));
  core::Pose T = twin.object_pose("cup");
  T.translation() += Eigen::Vector3d(0.0, 0.05, 0.12);
  twin.set_object_pose("cup", T);
  EXPECT_LT((twin.object_pose("cup").translation() - T.translation()).norm(), 1e-12);
  RenderOptions options;
  options.show_robot = false;
  const RenderedFrame frame = twin.render(options);
  // The cup's body mask is around the projection of its new centre.
  const cv::Mat mask = twin.part_masks(frame, "cup")[0].mask;
  const cv::Moments m = cv::moments(mask, true);
  ASSERT_GT(m.m00, 20.0);
  const Eigen::Vector3d centre = T * Eigen::Vector3d(0, 0, 0.04);
  const Eigen::Vector2d uv =
      twin.intrinsics().project(twin.T_base_camera_true().inverse() * centre);
  EXPECT_NEAR(m.m10 / m.m00, uv.x(), 4.0);
  EXPECT_NEAR(m.m01 / m.m00, uv.y(), 4.0);
  EXPECT_THROW(twin.set_object_pose("teapot", T), core::InputError);
  EXPECT_THROW(twin.object_pose("teapot"), core::InputError);
}

TEST(Twin, TheWitnessCameraSeesTheArmMoveAndLeavesTheObservationAlone) {
  Twin twin(test_options("lifting"));
  const cv::Mat camera_before = twin.render().rgb;
  const cv::Mat before = twin.render_witness();
  ASSERT_EQ(before.size(), camera_before.size());
  ASSERT_EQ(before.type(), CV_8UC3);
  EXPECT_GT(cv::norm(before, camera_before, cv::NORM_L1) / before.total(), 10.0)
      << "the witness looks from elsewhere";
  Eigen::VectorXd q = twin.arm_position();
  q[0] += 0.6;  // swing the arm about its base
  twin.reset_arm(q);
  const cv::Mat after = twin.render_witness();
  cv::Mat moved;
  cv::absdiff(before, after, moved);
  cv::cvtColor(moved, moved, cv::COLOR_BGR2GRAY);
  EXPECT_GT(cv::countNonZero(moved > 30), 500) << "the arm is in the witness's view";
  // Rendering the witness changes nothing the pipeline's camera sees of a still scene.
  twin.reset_arm(twin.arm_position() - Eigen::VectorXd::Unit(q.size(), 0) * 0.6);
  EXPECT_EQ(cv::norm(twin.render().rgb, camera_before, cv::NORM_INF), 0.0);
}

TEST(Twin, RestoringAStateReproducesTheSimulation) {
  Twin twin(test_options("pouring", LayoutLevel::kMild, 3));
  twin.advance(0.1);
  const TwinState state = twin.save_state();
  Eigen::VectorXd target = twin.arm_position();
  target(0) += 0.05;
  for (int i = 0; i < 20; ++i) twin.stream_arm_target(target);
  const Eigen::Vector3d cup = twin.object_pose("cup").translation();
  const Eigen::VectorXd q = twin.arm_position();
  // A hypothetical render in between must not disturb anything.
  twin.restore_state(state);
  core::Pose moved = twin.object_pose("cup");
  moved.translation().z() += 0.2;
  twin.set_object_pose("cup", moved);
  twin.render();
  twin.restore_state(state);
  for (int i = 0; i < 20; ++i) twin.stream_arm_target(target);
  // Equal up to solver round-off (MuJoCo's warm start is restored, its other scratch is not).
  EXPECT_LT((twin.arm_position() - q).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_LT((twin.object_pose("cup").translation() - cup).norm(), 1e-6);
}

TEST(Twin, ReportsTheCalibrationResidualNotTheTruth) {
  TwinOptions options = test_options("lifting");
  options.calibration.translation_m = 0.004;
  options.calibration.rotation_rad = 0.006;
  Twin twin(options);
  EXPECT_NEAR(core::translation_distance(twin.T_base_camera_true(), twin.T_base_camera_reported()),
              0.004, 1e-9);
  EXPECT_NEAR(core::rotation_distance(twin.T_base_camera_true(), twin.T_base_camera_reported()),
              0.006, 1e-9);
  Twin exact(testing::noiseless(test_options("lifting")));
  EXPECT_LT(core::translation_distance(exact.T_base_camera_true(), exact.T_base_camera_reported()),
            1e-12);
}

TEST(Twin, CaptureIsTheRenderWithSensorDegradation) {
  Twin twin(test_options("lifting", LayoutLevel::kFixed, 1, 320, 240));
  const RenderedFrame truth = twin.render();
  const hw::RgbdFrame frame = twin.capture();
  EXPECT_EQ(cv::norm(frame.rgb, truth.rgb, cv::NORM_INF), 0.0);
  // Table and objects (the floor far behind the table is noisier, as it should be).
  const cv::Mat valid = (frame.depth_m > 0.0f) & (truth.depth_m > 0.0f) & (truth.depth_m < 0.95f);
  cv::Mat difference;
  cv::absdiff(frame.depth_m, truth.depth_m, difference);
  const double rms = std::sqrt(cv::mean(difference.mul(difference), valid)[0]);
  // At 0.6-0.9 m the D435 model gives 1.5-3.5 mm RMS (plus 1 mm quantisation).
  EXPECT_GT(rms, 1e-3);
  EXPECT_LT(rms, 4e-3);
  EXPECT_GT(cv::countNonZero(truth.depth_m > 0.0f) - cv::countNonZero(frame.depth_m > 0.0f), 100);

  Twin exact(testing::noiseless(test_options("lifting", LayoutLevel::kFixed, 1, 320, 240)));
  EXPECT_EQ(cv::norm(exact.capture().depth_m, exact.render().depth_m, cv::NORM_INF), 0.0);
}

// The experiment runner runs trials in threads: twins (each with its own model, data and
// OSMesa context) built, stepped and rendered concurrently give the same results as alone.
TEST(Twin, TwinsInParallelThreadsBehaveAsAlone) {
  auto trial = [](std::uint64_t seed) {
    Twin twin(test_options("delivery", LayoutLevel::kModerate, seed));
    Eigen::VectorXd target = twin.arm_position();
    target(0) += 0.1;
    for (int i = 0; i < 20; ++i) twin.stream_arm_target(target);
    return std::make_pair(twin.render().rgb, twin.arm_position());
  };
  const auto alone = trial(3);
  std::pair<cv::Mat, Eigen::VectorXd> first, second;
  std::thread a([&] { first = trial(3); });
  std::thread b([&] { second = trial(3); });
  a.join();
  b.join();
  for (const auto* result : {&first, &second}) {
    EXPECT_EQ(cv::norm(result->first, alone.first, cv::NORM_INF), 0.0);
    EXPECT_EQ((result->second - alone.second).cwiseAbs().maxCoeff(), 0.0);
  }
}

TEST(Twin, RejectsAnUnknownTask) { EXPECT_THROW(Twin(test_options("juggling")), core::InputError); }

}  // namespace
}  // namespace gv2r::sim
