#include "hardware/realman/safety_guard.hpp"

#include <gtest/gtest.h>

#include "core/common/error.hpp"
#include "tests/hardware/realman_test_support.hpp"

namespace gv2r::hw::realman {
namespace {

using testing::home;
using testing::test_limits;

TEST(SafetyGuard, JointLimitsComeFromTheUrdfLessTheMargin) {
  const SafetyGuard guard(test_limits(false));
  Eigen::VectorXd q = home();
  EXPECT_TRUE(guard.configuration_problems(q).empty());
  q[1] = 2.2689 - 0.01;  // inside the URDF limit, inside the 0.02 margin band
  const auto problems = guard.configuration_problems(q);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems[0].find("joint_2"), std::string::npos) << problems[0];
  q[1] = 2.2689 - 0.03;
  EXPECT_TRUE(guard.configuration_problems(q).empty());
}

TEST(SafetyGuard, WrongSizeOrNonFiniteIsRefused) {
  const SafetyGuard guard(test_limits(false));
  EXPECT_FALSE(guard.configuration_problems(Eigen::VectorXd::Zero(6)).empty());
  Eigen::VectorXd q = home();
  q[3] = std::nan("");
  EXPECT_FALSE(guard.configuration_problems(q).empty());
}

TEST(SafetyGuard, StepCapIsTheSmallerOfStepAndSpeedCaps) {
  const SafetyGuard guard(test_limits(false));
  EXPECT_DOUBLE_EQ(guard.step_cap_rad(0.02), 0.5 * 0.02);  // speed cap binds
  EXPECT_DOUBLE_EQ(guard.step_cap_rad(1.0), SafetyGuard::kControllerStepLimitRad);  // 10 deg
  Eigen::VectorXd to = home();
  to[4] = 0.009;
  EXPECT_TRUE(guard.step_problems(home(), to, 0.02).empty());
  to[4] = 0.011;
  const auto problems = guard.step_problems(home(), to, 0.02);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems[0].find("joint_5"), std::string::npos) << problems[0];
}

TEST(SafetyGuard, WorkspaceBoxIsCheckedThroughTheForwardKinematics) {
  const SafetyGuard guard(test_limits(true));
  ASSERT_TRUE(guard.checks_workspace());
  Eigen::VectorXd q = home();
  q[0] = 0.9;  // x = 0.27 m, inside [-0.3, 0.3]
  EXPECT_TRUE(guard.configuration_problems(q).empty());
  q[0] = 1.1;  // x = 0.33 m
  const auto problems = guard.configuration_problems(q);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems[0].find("workspace box"), std::string::npos) << problems[0];
}

TEST(SafetyGuard, JointMoveIsSampledForTheWorkspace) {
  const SafetyGuard guard(test_limits(true));
  // A move whose end leaves the box is refused at the end itself.
  Eigen::VectorXd from = home(), to = home();
  to[2] = 1.2;  // z = 0.86 > 0.8
  const auto problems = guard.joint_move_problems(from, to);
  ASSERT_FALSE(problems.empty());
  EXPECT_NE(problems[0].find("workspace"), std::string::npos);
  to[2] = 0.9;
  EXPECT_TRUE(guard.joint_move_problems(from, to).empty());
}

TEST(SafetyGuard, JointMoveLeavingTheBoxMidwayIsRefused) {
  SafetyLimits limits = test_limits(false);
  // A forward kinematics that bulges out of the box half-way between two inside ends.
  limits.fk_base_tcp = [](const Eigen::VectorXd& q) {
    core::Pose T = core::Pose::Identity();
    T.translation() =
        Eigen::Vector3d(0.0, 0.0, 0.5 + 0.5 * std::sin(std::abs(q[0])) * (q[0] < 1.5));
    return T;
  };
  const SafetyGuard guard(limits);
  Eigen::VectorXd from = home(), to = home();
  to[0] = 3.0;  // sin(0)=0 at the start, the end has z = 0.5, the middle z = 0.5 + 0.5 sin(1.4)
  const auto problems = guard.joint_move_problems(from, to);
  ASSERT_FALSE(problems.empty());
  EXPECT_NE(problems[0].find("on the way"), std::string::npos) << problems[0];
}

TEST(SafetyGuard, ValidatePlanReportsEveryProblemWithItsIndex) {
  const SafetyGuard guard(test_limits(true));
  std::vector<Eigen::VectorXd> plan = testing::ramp(home(), 0, 0.005, 5);
  EXPECT_TRUE(guard.validate_plan(plan, 0.02).ok());
  plan[2][3] = 3.0;  // joint_4 beyond 2.356 and a huge step in and out
  const PlanCheck check = guard.validate_plan(plan, 0.02);
  ASSERT_FALSE(check.ok());
  EXPECT_NE(check.summary().find("point 2: joint_4"), std::string::npos) << check.summary();
  EXPECT_NE(check.summary().find("step 1->2"), std::string::npos) << check.summary();
  EXPECT_NE(check.summary().find("step 2->3"), std::string::npos) << check.summary();
  EXPECT_FALSE(guard.validate_plan({}, 0.02).ok());
}

TEST(SafetyGuard, ValidatePlanChecksTheApproachFromTheStart) {
  const SafetyGuard guard(test_limits(true));
  const std::vector<Eigen::VectorXd> plan = testing::ramp(home(), 2, 0.005, 3);
  Eigen::VectorXd start = home();
  EXPECT_TRUE(guard.validate_plan(plan, 0.02, &start).ok());
  start[2] = 1.5;  // the start itself is outside the box: the approach passes outside
  const PlanCheck check = guard.validate_plan(plan, 0.02, &start);
  ASSERT_FALSE(check.ok());
  EXPECT_NE(check.summary().find("approach"), std::string::npos) << check.summary();
}

TEST(SafetyGuard, InconsistentLimitsAreInputErrors) {
  SafetyLimits limits = test_limits();
  limits.max_step_rad = 0.2;  // > 10 deg
  EXPECT_THROW(SafetyGuard{limits}, core::InputError);
  limits = test_limits();
  limits.max_joint_speed_rad_s = 0.0;
  EXPECT_THROW(SafetyGuard{limits}, core::InputError);
  limits = test_limits();
  limits.workspace_base.min_m.z() = 0.9;  // above max
  EXPECT_THROW(SafetyGuard{limits}, core::InputError);
  limits = test_limits();
  limits.joint_limit_margin_rad = 4.0;
  EXPECT_THROW(SafetyGuard{limits}, core::InputError);
}

}  // namespace
}  // namespace gv2r::hw::realman
