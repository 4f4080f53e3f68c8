#include "core/trajectory/trajectory_planner.hpp"

#include <gtest/gtest.h>

#include "core/common/error.hpp"
#include "core/trajectory/ik_feasibility.hpp"
#include "core/trajectory/joint_smoothing.hpp"
#include "core/trajectory/time_parameterisation.hpp"
#include "tests/fixtures/motions.hpp"

namespace gv2r::core {
namespace {

class Planning : public ::testing::Test {
 protected:
  const KinematicChain chain = KinematicChain::from_urdf_file(KinematicChain::default_urdf_path());
  const TrajectoryOptions options = TrajectoryOptions::from_config(Config());
  IkWorkspace workspace{chain};
  Eigen::VectorXd q_grasp = (Eigen::VectorXd(7) << 0.0, 0.6, 0.0, 1.4, 0.0, 1.1, 0.0).finished();
  Pose T_base_grasp = chain.fk(q_grasp);

  // Lift 12 cm and tilt 50 degrees about a horizontal axis through the grasp point.
  TcpTrajectory lift_and_tilt(int frames = 61) const {
    return induce_tcp_trajectory(
        fixtures::lift_and_tilt(frames, T_base_grasp.translation(), 0.12, 50.0 * M_PI / 180.0),
        T_base_grasp);
  }
};

TEST_F(Planning, ReachableLiftAndTiltIsFeasibleFrameByFrame) {
  const TcpTrajectory tcp = lift_and_tilt();
  const IkFeasibilityReport report =
      check_ik_feasibility(chain, tcp, q_grasp, options.ik, workspace);
  ASSERT_EQ(report.frames.size(), tcp.size());
  EXPECT_TRUE(report.all_feasible);
  EXPECT_EQ(report.feasible_count, 61);
  EXPECT_TRUE(report.infeasible_indices().empty());
  for (size_t k = 0; k < report.frames.size(); ++k) {
    const auto& frame = report.frames[k];
    EXPECT_EQ(frame.index, static_cast<int>(k));
    EXPECT_EQ(frame.t, tcp[k].t);
    EXPECT_LT(frame.position_error_m, 1e-5);
    EXPECT_LT(frame.rotation_error_rad, 1e-4);
    EXPECT_TRUE(frame.causes.empty());
    // Warm starts keep consecutive solutions close (no branch flips).
    if (k > 0) {
      EXPECT_LT((frame.q - report.frames[k - 1].q).cwiseAbs().maxCoeff(), 0.2);
    }
  }
  EXPECT_LT((report.frames[0].q - q_grasp).norm(), 1e-9);
}

TEST_F(Planning, ATrajectoryTimedLongerThanTheBoundIsInfeasible) {
  // Frames alternating between two far-apart reachable poses: every frame is IK-feasible, but
  // the velocity limits stretch the timing far beyond the motion's own seconds.
  TcpTrajectory tcp = lift_and_tilt(40);
  for (size_t k = 1; k < tcp.size(); k += 2) tcp[k].T_base_tcp = tcp.back().T_base_tcp;
  const TrajectoryPlan loose = plan_joint_trajectory(chain, tcp, q_grasp, options, workspace);
  ASSERT_FALSE(loose.smoothed.trajectory.time_s.empty());
  const double duration = loose.smoothed.trajectory.time_s.back();
  EXPECT_GT(duration, 2.0 * 40 * options.frame_period_s) << "the jumps must stretch the timing";
  TrajectoryOptions bounded = options;
  bounded.max_duration_s = 0.5 * duration;
  const TrajectoryPlan plan = plan_joint_trajectory(chain, tcp, q_grasp, bounded, workspace);
  EXPECT_TRUE(plan.ik.all_feasible);
  EXPECT_FALSE(plan.within_duration);
  EXPECT_FALSE(plan.feasible);
  // The smooth motion of the same length stays within the default bound.
  const TrajectoryPlan smooth =
      plan_joint_trajectory(chain, lift_and_tilt(40), q_grasp, options, workspace);
  EXPECT_TRUE(smooth.within_duration);
  EXPECT_TRUE(smooth.feasible);
}

TEST_F(Planning, InfeasibleFramesAreReportedByIndexAndCause) {
  // The second half of the motion drags the TCP 1.2 m away from the base: out of reach.
  TcpTrajectory tcp = lift_and_tilt(20);
  for (size_t k = 10; k < tcp.size(); ++k) tcp[k].T_base_tcp.translation().x() += 1.2;
  const IkFeasibilityReport report =
      check_ik_feasibility(chain, tcp, q_grasp, options.ik, workspace);
  EXPECT_FALSE(report.all_feasible);
  EXPECT_EQ(report.feasible_count, 10);
  std::vector<int> expected;
  for (int k = 10; k < 20; ++k) expected.push_back(k);
  EXPECT_EQ(report.infeasible_indices(), expected);
  for (int k : expected) {
    const auto& causes = report.frames[static_cast<size_t>(k)].causes;
    ASSERT_FALSE(causes.empty());
    EXPECT_EQ(causes.front().rfind("position_error", 0), 0u) << causes.front();
    EXPECT_GT(report.frames[static_cast<size_t>(k)].position_error_m, 0.01);
    EXPECT_TRUE(chain.within_limits(report.frames[static_cast<size_t>(k)].q));
  }
}

TEST_F(Planning, OrientationBeyondTheThresholdIsItsOwnCause) {
  // A frame that misses only the orientation threshold names rotation_error: a large re-orientation
  // solved with a 3-iteration budget, a loose position threshold and a tiny orientation one.
  IkOptions strict = options.ik;
  strict.max_iterations = 3;  // stop early: the remaining rotation error is reported
  strict.backcheck_rotation_rad = 1e-6;
  strict.backcheck_position_m = 10.0;
  TcpTrajectory tcp = {{0, T_base_grasp, true}};
  tcp[0].T_base_tcp.linear() =
      Eigen::AngleAxisd(2.5, Eigen::Vector3d::UnitY()).toRotationMatrix() * T_base_grasp.linear();
  const IkFeasibilityReport report = check_ik_feasibility(chain, tcp, q_grasp, strict, workspace);
  ASSERT_FALSE(report.all_feasible);
  bool has_rotation_cause = false;
  for (const auto& cause : report.frames[0].causes)
    if (cause.rfind("rotation_error", 0) == 0) has_rotation_cause = true;
  EXPECT_TRUE(has_rotation_cause);
}

TEST_F(Planning, SmoothedTrajectoryRespectsVelocityLimitsAndPassesTheBackCheck) {
  const TrajectoryPlan plan =
      plan_joint_trajectory(chain, lift_and_tilt(), q_grasp, options, workspace);
  EXPECT_TRUE(plan.ik.all_feasible);
  EXPECT_TRUE(plan.smoothed.feasible);
  EXPECT_TRUE(plan.feasible);
  const JointTrajectory& joints = plan.smoothed.trajectory;
  ASSERT_GT(joints.q.size(), 10u);
  EXPECT_EQ(joints.time_s.front(), 0.0);
  for (size_t i = 1; i < joints.time_s.size(); ++i) {
    const double dt = joints.time_s[i] - joints.time_s[i - 1];
    EXPECT_GT(dt, 0.0);
    EXPECT_LE(dt, options.smoothing.output_period_s + 1e-12);
    const Eigen::ArrayXd speed = (joints.q[i] - joints.q[i - 1]).array().abs() / dt;
    EXPECT_TRUE(
        (speed <= options.smoothing.velocity_scale * chain.velocity_limits().array() * (1 + 1e-6))
            .all());
    EXPECT_TRUE(chain.within_limits(joints.q[i]));
  }
  EXPECT_LE(plan.smoothed.max_velocity_ratio, options.smoothing.velocity_scale + 1e-9);
  EXPECT_LT(plan.smoothed.max_position_error_m, options.ik.backcheck_position_m);
  EXPECT_LT(plan.smoothed.max_rotation_error_rad, options.ik.backcheck_rotation_rad);
  EXPECT_TRUE(plan.smoothed.infeasible_samples.empty());
  // The duration covers the 60 nominal frame periods at least.
  EXPECT_GE(joints.time_s.back(), 60 * options.frame_period_s - 1e-9);
  EXPECT_NEAR(joints.time_s.back(), plan.smoothed.waypoint_time_s.back(), 1e-9);
  // It starts where the robot is, at rest at the grasp configuration.
  EXPECT_LT((joints.q.front() - q_grasp).cwiseAbs().maxCoeff(), 1e-3);
}

TEST_F(Planning, FastMotionIsSlowedToTheVelocityLimit) {
  // A 90 degree tilt squeezed into 5 frames: the timing must stretch.
  const TcpTrajectory tcp = induce_tcp_trajectory(
      fixtures::lift_and_tilt(5, T_base_grasp.translation(), 0.0, M_PI / 2), T_base_grasp);
  const TrajectoryPlan plan = plan_joint_trajectory(chain, tcp, q_grasp, options, workspace);
  ASSERT_TRUE(plan.ik.all_feasible);
  EXPECT_GT(plan.smoothed.waypoint_time_s.back(), 4 * options.frame_period_s);
  EXPECT_LE(plan.smoothed.max_velocity_ratio, options.smoothing.velocity_scale + 1e-9);
  // Given deliberately too short waypoint times, smoothing itself stretches them.
  std::vector<Eigen::VectorXd> waypoints;
  for (const auto& frame : plan.ik.frames) waypoints.push_back(frame.q);
  const std::vector<double> rushed = {0.0, 0.01, 0.02, 0.03, 0.04};
  const SmoothedTrajectory smoothed =
      smooth_joint_trajectory(chain, tcp, waypoints, rushed, options.smoothing, options.ik);
  EXPECT_GT(smoothed.waypoint_time_s.back(), 0.04);
  EXPECT_LE(smoothed.max_velocity_ratio, options.smoothing.velocity_scale + 1e-9);
}

TEST_F(Planning, EdgeCasesAndBadInput) {
  EXPECT_FALSE(plan_joint_trajectory(chain, {}, q_grasp, options, workspace).feasible);
  // One frame: a single sample at t = 0.
  const TrajectoryPlan single =
      plan_joint_trajectory(chain, {{0, T_base_grasp, true}}, q_grasp, options, workspace);
  EXPECT_TRUE(single.feasible);
  ASSERT_EQ(single.smoothed.trajectory.q.size(), 1u);
  EXPECT_THROW(smooth_joint_trajectory(chain, {{0, T_base_grasp, true}}, {q_grasp, q_grasp},
                                       {0.0, 0.1}, options.smoothing, options.ik),
               InputError);
  Config config;
  config.set("trajectory.smooth_window=4");
  EXPECT_THROW(TrajectoryOptions::from_config(config), InputError);
  Config scale;
  scale.set("trajectory.velocity_scale=1.5");
  EXPECT_THROW(TrajectoryOptions::from_config(scale), InputError);
}

}  // namespace
}  // namespace gv2r::core
