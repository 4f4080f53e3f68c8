#include "core/pipeline/plan.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "core/io/json_file.hpp"
#include "tests/common/shared_data.hpp"
#include "tests/fixtures/motions.hpp"
#include "tests/fixtures/synthetic_rgbd.hpp"

namespace gv2r::core {
namespace {
namespace fs = std::filesystem;

class PlanOnTheBox : public ::testing::Test {
 protected:
  const Config config;
  const KinematicChain chain = KinematicChain::from_urdf_file(KinematicChain::default_urdf_path());
  const GripperModel gripper = GripperModel::from_urdf_file(KinematicChain::default_urdf_path());
  const SceneBundle scene = fixtures::render_on_table(fixtures::Box{}, fixtures::default_camera(),
                                                      fixtures::vga_intrinsics());

  // A pouring-like verified motion of the box: lift 10 cm and tilt 40 degrees about a
  // horizontal axis through its centre (the base x axis: the arm rolls its wrist), 41 frames.
  static VerificationResult lift_and_tilt(int frames = 41) {
    VerificationResult result;
    result.selected = "c0";
    result.motion = fixtures::lift_and_tilt(frames, Eigen::Vector3d(0.4, 0.0, 0.04), 0.10,
                                            40.0 * M_PI / 180.0, Eigen::Vector3d::UnitX());
    return result;
  }
};

TEST_F(PlanOnTheBox, LiftAndTiltGivesAFeasiblePlan) {
  const VerificationResult verification = lift_and_tilt();
  const Plan plan = make_plan(scene, verification, config, chain, gripper);
  ASSERT_TRUE(plan.feasible) << plan.failure.value_or("");
  EXPECT_FALSE(plan.failure);
  EXPECT_EQ(plan.selected_candidate.value_or(""), "c0");
  EXPECT_EQ(plan.joint_names.size(), 7u);
  const ScoredGrasp* grasp = plan.grasps.best();
  ASSERT_NE(grasp, nullptr);
  EXPECT_EQ(grasp->candidate.source, "antipodal");
  EXPECT_TRUE(grasp->mask_valid);
  EXPECT_EQ(grasp->E_c, 0.0);
  // Frame 0 is the grasp; every frame is T_base_tcp(t) = dT_base(t) * T_base_tcp(0).
  ASSERT_EQ(plan.tcp_trajectory.size(), 41u);
  for (size_t k = 0; k < plan.tcp_trajectory.size(); ++k) {
    const Pose expected = verification.motion[k].dT_base * grasp->candidate.T_base_tcp;
    EXPECT_LT((plan.tcp_trajectory[k].T_base_tcp.matrix() - expected.matrix()).norm(), 1e-12);
  }
  EXPECT_TRUE(plan.trajectory.ik.all_feasible);
  EXPECT_TRUE(plan.trajectory.smoothed.feasible);
  const auto& times = plan.trajectory.smoothed.trajectory.time_s;
  ASSERT_GT(times.size(), 40u);
  for (size_t i = 1; i < times.size(); ++i) EXPECT_GT(times[i], times[i - 1]);
}

TEST_F(PlanOnTheBox, PlanJsonHoldsEverythingTheExecutorNeeds) {
  const Plan plan = make_plan(scene, lift_and_tilt(), config, chain, gripper);
  const fs::path out = fs::path(GV2R_TEST_OUTPUT_DIR) / "plan_box";
  fs::remove_all(out);
  write_plan(out, plan, config);
  ASSERT_TRUE(fs::exists(out / "config.yaml"));
  const nlohmann::json j = read_json_file(out / "plan.json");
  EXPECT_TRUE(j.at("feasible").get<bool>());
  EXPECT_TRUE(j.at("failure").is_null());
  EXPECT_EQ(j.at("selected_candidate"), "c0");
  EXPECT_EQ(j.at("joint_names").size(), 7u);
  const auto& grasp = j.at("grasp");
  EXPECT_EQ(grasp.at("T_base_tcp").size(), 16u);
  EXPECT_EQ(grasp.at("T_base_pregrasp").size(), 16u);
  EXPECT_EQ(grasp.at("q_grasp").size(), 7u);
  EXPECT_EQ(grasp.at("q_pregrasp").size(), 7u);
  for (const char* key : {"width_m", "s", "S", "E_m", "E_r", "E_c"})
    EXPECT_TRUE(grasp.at(key).is_number()) << key;
  EXPECT_EQ(j.at("tcp_trajectory").size(), 41u);
  EXPECT_EQ(j.at("frames").size(), 41u);
  EXPECT_EQ(j.at("frames")[3].at("q").size(), 7u);
  EXPECT_TRUE(j.at("infeasible_frames").empty());
  const auto& joints = j.at("joint_trajectory");
  EXPECT_EQ(joints.at("points").size(), plan.trajectory.smoothed.trajectory.q.size());
  EXPECT_EQ(joints.at("points")[1].at("t"), plan.trajectory.smoothed.trajectory.time_s[1]);
  EXPECT_EQ(joints.at("joint_names"), j.at("joint_names"));
  EXPECT_EQ(joints.at("waypoint_time_s").size(), 41u);
  EXPECT_TRUE(joints.at("back_check").at("feasible").get<bool>());
  EXPECT_GT(j.at("grasp_candidates").at("total").get<int>(), 0);
  // The grasp pose round-trips through the file.
  const Pose T =
      pose_from_row_major(grasp.at("T_base_tcp").get<std::vector<double>>(), "plan.json");
  EXPECT_LT((T.matrix() - plan.grasps.best()->candidate.T_base_tcp.matrix()).norm(), 1e-9);
}

TEST_F(PlanOnTheBox, NoAcceptedCandidateMeansNoPlan) {
  VerificationResult none;
  const Plan plan = make_plan(scene, none, config, chain, gripper);
  EXPECT_FALSE(plan.feasible);
  EXPECT_EQ(plan.failure.value_or(""), "no_accepted_candidate");
  EXPECT_TRUE(plan_to_json(plan).at("grasp").is_null());
}

TEST_F(PlanOnTheBox, AMaskWithoutTheObjectMeansNoGrasp) {
  SceneBundle wrong = scene;
  wrong.parts[0].mask = cv::Mat::zeros(scene.depth_m.size(), CV_8U);
  wrong.parts[0].mask(cv::Rect(20, 350, 120, 100)).setTo(255);
  const Plan plan = make_plan(wrong, lift_and_tilt(), config, chain, gripper);
  EXPECT_FALSE(plan.feasible);
  EXPECT_EQ(plan.failure.value_or(""), "no_grasp");
}

TEST_F(PlanOnTheBox, MotionOutOfReachIsAWorkspaceLimitWithTheFramesNamed) {
  // The second half of the motion carries the object 0.8 m further away.
  VerificationResult verification = lift_and_tilt(20);
  for (size_t k = 10; k < verification.motion.size(); ++k)
    verification.motion[k].dT_base.pretranslate(Eigen::Vector3d(0.8, 0.0, 0.0));
  const Plan plan = make_plan(scene, verification, config, chain, gripper);
  EXPECT_FALSE(plan.feasible);
  EXPECT_EQ(plan.failure.value_or(""), "workspace_limit");
  const std::vector<int> infeasible = plan.trajectory.ik.infeasible_indices();
  ASSERT_FALSE(infeasible.empty());
  EXPECT_GE(infeasible.front(), 10);
  const nlohmann::json j = plan_to_json(plan);
  EXPECT_EQ(j.at("infeasible_frames").get<std::vector<int>>(), infeasible);
  EXPECT_FALSE(j.at("frames")[static_cast<size_t>(infeasible.front())].at("causes").empty());
}

TEST_F(PlanOnTheBox, ExternalGraspsReplaceTheBuiltInSampler) {
  Pose T = Pose::Identity();
  T.linear().col(0) = Eigen::Vector3d(0, -1, 0);
  T.linear().col(1) = Eigen::Vector3d(-1, 0, 0);
  T.linear().col(2) = Eigen::Vector3d(0, 0, -1);
  T.translation() = Eigen::Vector3d(0.4, 0.0, 0.07);
  const std::vector<GraspCandidate> external = {{T, 0.05, 0.7, "anygrasp"}};
  const Plan plan = make_plan(scene, lift_and_tilt(), config, chain, gripper, &external);
  ASSERT_EQ(plan.grasps.scored.size(), 1u);
  ASSERT_NE(plan.grasps.best(), nullptr);
  EXPECT_EQ(plan.grasps.best()->candidate.source, "anygrasp");
  EXPECT_TRUE(plan.feasible) << plan.failure.value_or("");
}

TEST(PlanOnTheRealScene, RunsOnTheWateringCan) {
  GV2R_SKIP_WITHOUT_SHARED_DATA();
  // The real observation with its placeholder extrinsics puts the can behind the robot base:
  // grasps are found on the can, but no trajectory is reachable.
  const SceneBundle scene =
      read_scene_bundle(std::string(GV2R_SHARED_DATA_DIR) + "/rigvid-wateringcan/scene");
  const Config config;
  const auto chain = KinematicChain::from_urdf_file(KinematicChain::default_urdf_path());
  const auto gripper = GripperModel::from_urdf_file(KinematicChain::default_urdf_path());
  VerificationResult verification;
  verification.selected = "c0";
  verification.motion = fixtures::lift_and_tilt(20, Eigen::Vector3d(-0.4, 0.1, 0.3), 0.05, 0.3);
  const Plan plan = make_plan(scene, verification, config, chain, gripper);
  ASSERT_NE(plan.grasps.best(), nullptr);
  EXPECT_FALSE(plan.feasible);
  EXPECT_EQ(plan.failure.value_or(""), "workspace_limit");
  EXPECT_FALSE(plan.grasps.best()->reachable);
}

}  // namespace
}  // namespace gv2r::core
