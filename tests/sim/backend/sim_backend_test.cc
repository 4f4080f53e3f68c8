#include "sim/backend/sim_backend.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/common/error.hpp"
#include "tests/sim/twin_fixture.hpp"

namespace gv2r::sim {
namespace {

hw::BackendOptions options(const std::string& task, const std::string& seed = "2",
                           const std::string& perturb = "mild") {
  hw::BackendOptions o;
  o.values = {{"task", task}, {"seed", seed}, {"perturb", perturb}};
  o.config.set("sim.image_width=160");
  o.config.set("sim.image_height=120");
  return o;
}

TEST(SimBackend, IsRegisteredByNameAndDrivesTheTwinThroughTheInterface) {
  register_backend();
  const auto names = hw::backend_names();
  EXPECT_NE(std::find(names.begin(), names.end(), "sim"), names.end());
  hw::Backend backend = hw::make_backend("sim", options("lifting"));
  const std::shared_ptr<Twin> twin = twin_of(backend);
  ASSERT_TRUE(twin);
  EXPECT_EQ(twin->task().name(), "lifting");
  EXPECT_EQ(twin->options().task_params.level, LayoutLevel::kMild);

  const hw::RgbdFrame frame = backend.camera->capture();
  EXPECT_EQ(frame.rgb.cols, 160);
  EXPECT_EQ(frame.depth_m.type(), CV_32F);
  EXPECT_EQ(backend.camera->intrinsics().width, 160);
  EXPECT_TRUE(backend.camera->T_base_camera().isApprox(twin->T_base_camera_reported(), 0.0));

  ASSERT_EQ(backend.arm->dof(), 7);
  const hw::JointState state = backend.arm->joint_state();
  Eigen::VectorXd target = state.position_rad;
  target(0) += 0.2;
  backend.arm->move_to_joints(target, 0.5);
  EXPECT_LT((backend.arm->joint_state().position_rad - target).cwiseAbs().maxCoeff(), 5e-3);
  EXPECT_GT(backend.arm->joint_state().stamp_s, state.stamp_s);
  const double t0 = twin->time_s();
  target(0) += 0.01;
  backend.arm->stream_joint_target(target);
  EXPECT_NEAR(twin->time_s() - t0, backend.arm->stream_period_s(), 1e-9);
  backend.arm->stop();

  backend.gripper->close(10.0);
  EXPECT_LT(backend.gripper->width_m(), 0.003);
  EXPECT_FALSE(backend.gripper->holding_object());
  backend.gripper->open();
  EXPECT_NEAR(backend.gripper->width_m(), 0.08, 1e-3);
}

// The arm reports its per-period step limit as its stream speed cap: a streamer that keeps to
// the cap (as hw::execute does, 2 % under it) never trips the limit, one over it does.
TEST(SimBackend, ReportsTheStreamStepLimitAsItsSpeedCap) {
  register_backend();
  hw::Backend backend = hw::make_backend("sim", options("lifting"));
  const std::shared_ptr<Twin> twin = twin_of(backend);
  const double cap = backend.arm->max_stream_speed_rad_s();
  ASSERT_TRUE(std::isfinite(cap));
  const double period = backend.arm->stream_period_s();
  EXPECT_NEAR(cap * period, twin->options().arm.max_stream_step_rad, 1e-12);
  Eigen::VectorXd target = backend.arm->joint_state().position_rad;
  for (int i = 0; i < 3; ++i) {
    target(1) += 0.98 * cap * period;
    EXPECT_NO_THROW(backend.arm->stream_joint_target(target));
  }
  target(1) += 1.05 * cap * period;
  EXPECT_THROW(backend.arm->stream_joint_target(target), std::runtime_error);
  backend.arm->stop();
}

TEST(SimBackend, RejectsBadOptionsAsInputErrors) {
  register_backend();
  EXPECT_THROW(hw::make_backend("sim", options("")), core::InputError);
  EXPECT_THROW(hw::make_backend("sim", options("juggling")), core::InputError);
  EXPECT_THROW(hw::make_backend("sim", options("lifting", "-3")), core::InputError);
  EXPECT_THROW(hw::make_backend("sim", options("lifting", "2", "wild")), core::InputError);
  hw::Backend other;
  EXPECT_EQ(twin_of(other), nullptr);
}

}  // namespace
}  // namespace gv2r::sim
