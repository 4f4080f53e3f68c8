// The executed trajectory the executor records (ExecutionResult::control) and its trial.json
// form (execution_to_json): every streamed target with its phase and TCP pose, in time order,
// the follow phase aligned with the plan's trajectory time.

#include "hardware/execution/execution_record.hpp"

#include <gtest/gtest.h>

#include <map>
#include <memory>
#include <set>

#include "hardware/fake/kinematic_fake_arm.hpp"
#include "hardware/fake/kinematic_fake_gripper.hpp"

namespace gv2r::hw {
namespace {

class BlankCamera : public RgbdCamera {
 public:
  RgbdFrame capture() override {
    return {0.0, cv::Mat::zeros(48, 64, CV_8UC3), cv::Mat::zeros(48, 64, CV_32F)};
  }
  core::Intrinsics intrinsics() const override { return {64, 48, 50.0, 50.0, 32.0, 24.0}; }
  core::Pose T_base_camera() const override { return core::Pose::Identity(); }
};

core::Plan small_plan() {
  core::Plan plan;
  plan.feasible = true;
  core::ScoredGrasp grasp;
  grasp.q_pregrasp = Eigen::VectorXd::Zero(7);
  grasp.q_pregrasp[1] = 0.3;
  grasp.q_grasp = grasp.q_pregrasp;
  grasp.q_grasp[3] = 0.2;
  plan.grasps.scored.push_back(grasp);
  plan.grasps.selected = 0;
  auto& trajectory = plan.trajectory.smoothed.trajectory;
  for (int k = 0; k <= 20; ++k) {
    trajectory.time_s.push_back(0.05 * k);
    Eigen::VectorXd q = grasp.q_grasp;
    q[0] = 0.01 * k;
    trajectory.q.push_back(q);
  }
  return plan;
}

// `arm`, a gripper that closes on a 3 cm object and a blank camera.
Backend small_backend(std::unique_ptr<Arm> arm) {
  Backend backend;
  backend.arm = std::move(arm);
  auto gripper = std::make_unique<fake::KinematicFakeGripper>(0.08);
  gripper->set_object_width(0.03);
  backend.gripper = std::move(gripper);
  backend.camera = std::make_unique<BlankCamera>();
  return backend;
}

ExecutionOptions short_options() {
  ExecutionOptions options;
  options.descent_duration_s = 0.4;
  options.settle_s = 0.2;
  return options;
}

TEST(ExecutionRecord, EveryStreamedTargetIsRecordedWithItsPhaseAndTcp) {
  const auto chain =
      core::KinematicChain::from_urdf_file(core::KinematicChain::default_urdf_path());
  Backend backend =
      small_backend(std::make_unique<fake::KinematicFakeArm>(Eigen::VectorXd::Zero(7), 0.02));
  const core::Plan plan = small_plan();
  const ExecutionResult r =
      execute_plan(backend, chain, plan, {}, cv::Mat(), short_options(), nullptr);
  ASSERT_TRUE(r.completed) << r.failure_detail;
  EXPECT_DOUBLE_EQ(r.control_period_s, 0.02);
  // One sample per stream period of each phase (+-1 for the rounding of duration / period).
  std::map<std::string, int> per_phase;
  for (const ControlSample& c : r.control) ++per_phase[c.phase];
  EXPECT_EQ(per_phase["pregrasp"], 1);
  EXPECT_NEAR(per_phase["descent"], 20, 1);
  EXPECT_NEAR(per_phase["close"], 10, 1);
  EXPECT_NEAR(per_phase["to_start"], 10, 1);
  EXPECT_NEAR(per_phase["follow"], 51, 1);
  EXPECT_NEAR(per_phase["settle"], 10, 1);
  ASSERT_GT(r.control.size(), 30u);
  EXPECT_STREQ(r.control.front().phase, "pregrasp");
  EXPECT_TRUE(r.control.front().q.isApprox(plan.grasps.best()->q_pregrasp, 1e-12));
  size_t last_descent = 0;
  for (size_t i = 0; i < r.control.size(); ++i)
    if (std::string(r.control[i].phase) == "descent") last_descent = i;
  EXPECT_TRUE(r.control[last_descent].q.isApprox(plan.grasps.best()->q_grasp, 1e-9));
  std::set<std::string> phases;
  for (size_t i = 0; i < r.control.size(); ++i) {
    phases.insert(r.control[i].phase);
    if (i > 0) {
      EXPECT_NEAR(r.control[i].t_s - r.control[i - 1].t_s, 0.02, 1e-9) << i;
    }
    EXPECT_TRUE(r.control[i].T_base_tcp.isApprox(chain.fk(r.control[i].q), 1e-12)) << i;
  }
  EXPECT_EQ(phases, (std::set<std::string>{"pregrasp", "descent", "close", "to_start", "follow",
                                           "settle"}));
  // Trajectory time t of the follow phase is control time follow_start_s + t.
  const auto& trajectory = plan.trajectory.smoothed.trajectory;
  for (const ControlSample& c : r.control)
    if (std::string(c.phase) == "follow") {
      const double t = c.t_s - r.follow_start_s;
      const size_t k = static_cast<size_t>(std::lround(t / 0.05));
      if (std::fabs(t - 0.05 * k) < 1e-9 && k < trajectory.q.size()) {
        EXPECT_TRUE(c.q.isApprox(trajectory.q[k], 1e-9)) << "t " << t;
      }
    }

  const nlohmann::json j = execution_to_json(r, chain.joint_names());
  EXPECT_EQ(j["samples"].get<size_t>(), r.samples.size());
  EXPECT_EQ(j["control"].size(), r.control.size());
  EXPECT_EQ(j["joint_names"].size(), 7u);
  EXPECT_EQ(j["control"][0]["phase"], "pregrasp");
  EXPECT_EQ(j["control"][5]["q"].size(), 7u);
  EXPECT_EQ(j["control"][5]["T_base_tcp"].size(), 16u);
  EXPECT_NEAR(j["control"][30]["q"][3].get<double>(), r.control[30].q[3], 1e-6);
  ASSERT_EQ(j["measurements"].size(), r.samples.size());
  ASSERT_FALSE(r.samples.empty());
  // The blank camera gives no depth: no measurement, written as null, not as zero.
  EXPECT_TRUE(j["measurements"][0]["depth_error_mm"].is_null());
  EXPECT_FALSE(j["measurements"][0]["measured"].get<bool>());
}

// An arm that lags its targets by a constant 0.01 rad on joint 0, as a real controller's
// tracking error would: what it reports is not what it was sent.
class LaggingArm : public fake::KinematicFakeArm {
 public:
  using KinematicFakeArm::KinematicFakeArm;
  JointState joint_state() override {
    JointState state = KinematicFakeArm::joint_state();
    state.position_rad[0] -= kLagRad;
    return state;
  }
  static constexpr double kLagRad = 0.01;
};

TEST(ExecutionRecord, TheJointStatesAreWhatTheArmReportedAtEveryCameraRead) {
  const auto chain =
      core::KinematicChain::from_urdf_file(core::KinematicChain::default_urdf_path());
  Backend backend = small_backend(std::make_unique<LaggingArm>(Eigen::VectorXd::Zero(7), 0.02));
  ExecutionOptions options = short_options();
  options.measure_period_s = 0.1;
  const ExecutionResult r =
      execute_plan(backend, chain, small_plan(), {}, cv::Mat(), options, nullptr);
  ASSERT_TRUE(r.completed) << r.failure_detail;
  // One read per measure period over the whole execution (~2.6 s of control time).
  const double duration = r.control.back().t_s - r.control.front().t_s;
  EXPECT_NEAR(static_cast<double>(r.measured.size()), duration / 0.1, 2.0);
  std::map<double, const ControlSample*> commanded;
  for (const ControlSample& c : r.control) commanded[c.t_s] = &c;
  for (const ControlSample& m : r.measured) {
    const auto c = commanded.find(m.t_s);
    ASSERT_NE(c, commanded.end()) << "a read at " << m.t_s << " s between control samples";
    EXPECT_STREQ(m.phase, c->second->phase);
    EXPECT_NEAR(c->second->q[0] - m.q[0], LaggingArm::kLagRad, 1e-12) << m.t_s;
    EXPECT_TRUE(m.q.tail(6).isApprox(c->second->q.tail(6), 1e-12)) << m.t_s;
    EXPECT_TRUE(m.T_base_tcp.isApprox(chain.fk(m.q), 1e-12)) << m.t_s;
  }
  const nlohmann::json j = execution_to_json(r, chain.joint_names());
  ASSERT_EQ(j["joint_states"].size(), r.measured.size());
  EXPECT_NEAR(j["joint_states"][3]["q"][0].get<double>(), r.measured[3].q[0], 1e-6);
  EXPECT_EQ(j["joint_states"][3]["T_base_tcp"].size(), 16u);
}

}  // namespace
}  // namespace gv2r::hw
