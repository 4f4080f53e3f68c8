#include "core/grasp/grasp_selection.hpp"

#include <gtest/gtest.h>

#include "core/common/error.hpp"
#include "core/grasp/antipodal_sampler.hpp"
#include "tests/fixtures/motions.hpp"
#include "tests/fixtures/synthetic_rgbd.hpp"

namespace gv2r::core {
namespace {

Pose top_down_at(const Eigen::Vector3d& p_base) {
  Pose T = Pose::Identity();
  T.linear().col(0) = Eigen::Vector3d(0, -1, 0);  // closing across the box's narrow side
  T.linear().col(1) = Eigen::Vector3d(-1, 0, 0);
  T.linear().col(2) = Eigen::Vector3d(0, 0, -1);  // approach straight down
  T.translation() = p_base;
  return T;
}

class SelectionOnTheBox : public ::testing::Test {
 protected:
  const Config config;
  const KinematicChain chain = KinematicChain::from_urdf_file(KinematicChain::default_urdf_path());
  const GripperModel gripper = GripperModel::from_urdf_file(KinematicChain::default_urdf_path());
  const SceneBundle bundle = fixtures::render_on_table(fixtures::Box{}, fixtures::default_camera(),
                                                       fixtures::vga_intrinsics());
  const GraspScene scene = GraspScene::from_bundle(bundle, GraspSceneOptions::from_config(config));
  const IkOptions ik = IkOptions::from_config(config);
  GraspSelectionOptions options = GraspSelectionOptions::from_config(config);

  std::vector<GraspCandidate> generated() const {
    return sample_antipodal_grasps(scene, gripper, AntipodalOptions::from_config(config));
  }
};

TEST_F(SelectionOnTheBox, ChoosesAMaskValidReachableCollisionFreeGrasp) {
  const auto candidates = generated();
  ASSERT_FALSE(candidates.empty());
  const GraspSelection selection =
      select_grasp(scene, gripper, chain, candidates, options, ik, nullptr);
  ASSERT_EQ(selection.scored.size(), candidates.size());
  const ScoredGrasp* best = selection.best();
  ASSERT_NE(best, nullptr);
  EXPECT_TRUE(best->mask_valid);
  EXPECT_GE(best->mask_fraction, 0.99);
  EXPECT_EQ(best->E_c, 0.0);
  EXPECT_TRUE(best->reachable);
  EXPECT_GT(std::abs(best->candidate.T_base_tcp.linear().col(0).y()),
            std::cos(10.0 * M_PI / 180.0));
  EXPECT_NEAR(best->candidate.width_m, 0.05, 0.003);
  // FK of the grasp solution reaches the grasp; the pre-grasp is 8 cm back along the approach.
  EXPECT_LT(translation_distance(chain.fk(best->q_grasp), best->candidate.T_base_tcp), 1e-4);
  EXPECT_NEAR(
      (best->T_base_pregrasp.translation() - best->candidate.T_base_tcp.translation()).norm(), 0.08,
      1e-12);
  EXPECT_LT(translation_distance(chain.fk(best->q_pregrasp), best->T_base_pregrasp), 1e-4);
  // S_j = s_j - lambda_m E_m - lambda_r E_r - lambda_c E_c, sorted best first.
  for (size_t i = 0; i < selection.scored.size(); ++i) {
    const ScoredGrasp& g = selection.scored[i];
    EXPECT_NEAR(g.S,
                g.candidate.score - options.lambda_mask * g.E_m - options.lambda_reach * g.E_r -
                    options.lambda_collision * g.E_c,
                1e-12);
    if (i > 0 && g.mask_valid) {
      EXPECT_LE(g.S, selection.scored[i - 1].S);
    }
  }
}

TEST_F(SelectionOnTheBox, ReachableGraspsKeepTheArmAboveTheTable) {
  const auto candidates = generated();
  ASSERT_FALSE(candidates.empty());
  ASSERT_TRUE(scene.table().has_value());
  const GraspSelection selection =
      select_grasp(scene, gripper, chain, candidates, options, ik, nullptr);
  int reachable = 0;
  std::vector<Pose> frames;
  Pose tip;
  for (const ScoredGrasp& g : selection.scored) {
    if (!g.reachable) continue;
    ++reachable;
    EXPECT_TRUE(g.arm_clears_table);
    for (const Eigen::VectorXd* q : {&g.q_grasp, &g.q_pregrasp}) {
      chain.fk_all(*q, frames, tip);
      for (size_t i = 1; i < frames.size(); ++i)
        EXPECT_GE(scene.table()->signed_distance(frames[i].translation()),
                  options.arm_table_clearance_m);
    }
  }
  EXPECT_GT(reachable, 0);
  // A clearance no arm pose over the box can keep: no grasp is reachable.
  GraspSelectionOptions high = options;
  high.arm_table_clearance_m = 0.6;
  const GraspSelection none = select_grasp(scene, gripper, chain, candidates, high, ik, nullptr);
  for (const ScoredGrasp& g : none.scored) {
    EXPECT_FALSE(g.reachable);
    EXPECT_FALSE(g.arm_clears_table && g.mask_valid);
  }
}

TEST_F(SelectionOnTheBox, PenalisesCollisionAndUnreachableGrasps) {
  const GraspCandidate good{top_down_at({0.4, 0.0, 0.07}), 0.05, 0.9, "test"};
  // Fingers closed too far: they cut through the box (the width is the pad distance used for E_c).
  const GraspCandidate colliding{top_down_at({0.4, 0.0, 0.07}), 0.0, 0.9, "test"};
  const GraspSelection selection =
      select_grasp(scene, gripper, chain, {colliding, good}, options, ik, nullptr);
  ASSERT_NE(selection.best(), nullptr);
  EXPECT_EQ(selection.best()->candidate.width_m, 0.05);
  EXPECT_EQ(selection.scored[0].E_c, 0.0);
  EXPECT_GT(selection.scored[1].E_c, 0.0);
  EXPECT_LT(selection.scored[1].S, selection.scored[0].S);

  // A candidate on a phantom object far out of reach (mask check off to isolate E_r).
  options.mask_min_fraction = 0.0;
  options.mask_min_points = 0;
  const GraspCandidate far{top_down_at({1.5, 0.0, 0.07}), 0.05, 0.9, "test"};
  const GraspSelection reach = select_grasp(scene, gripper, chain, {far}, options, ik, nullptr);
  EXPECT_FALSE(reach.scored[0].reachable);
  EXPECT_EQ(reach.scored[0].E_r, 1.0);
}

TEST_F(SelectionOnTheBox, AMaskThatExcludesTheObjectYieldsNoGrasp) {
  const auto candidates = generated();
  ASSERT_FALSE(candidates.empty());
  SceneBundle wrong = bundle;
  wrong.parts[0].mask = cv::Mat::zeros(bundle.depth_m.size(), CV_8U);
  wrong.parts[0].mask(cv::Rect(20, 350, 120, 100)).setTo(255);
  const GraspScene wrong_scene =
      GraspScene::from_bundle(wrong, GraspSceneOptions::from_config(config));
  const GraspSelection selection =
      select_grasp(wrong_scene, gripper, chain, candidates, options, ik, nullptr);
  EXPECT_EQ(selection.best(), nullptr);
  for (const auto& g : selection.scored) {
    EXPECT_FALSE(g.mask_valid);
    EXPECT_EQ(g.E_m, 1.0);
  }
  EXPECT_EQ(select_grasp(scene, gripper, chain, {}, options, ik, nullptr).best(), nullptr);
}

TEST_F(SelectionOnTheBox, TrajectoryAwareModePrefersAGraspWhoseWholeMotionIsFeasible) {
  // Two grasps over the box; the far one scores higher but the motion (slide away from
  // the robot by 5 cm) takes it out of reach.
  options.lambda_reach = 0.0;  // isolate the trajectory check from manipulability
  const GraspCandidate far{top_down_at({0.43, 0.0, 0.07}), 0.05, 0.95, "test"};
  const GraspCandidate near{top_down_at({0.37, 0.0, 0.07}), 0.05, 0.90, "test"};
  std::vector<MotionSample> motion;
  for (int t = 0; t < 30; ++t) {
    Pose dT = Pose::Identity();
    dT.translation() = Eigen::Vector3d(0.05 * t / 29.0, 0.0, 0.0);
    motion.push_back({t, dT, true});
  }
  TrajectoryContext context{&motion, TrajectoryOptions::from_config(config)};

  options.trajectory_aware = false;  // the paper's argmax
  const GraspSelection paper =
      select_grasp(scene, gripper, chain, {far, near}, options, ik, &context);
  ASSERT_NE(paper.best(), nullptr);
  ASSERT_TRUE(paper.scored[0].reachable && paper.scored[1].reachable);
  EXPECT_NEAR(paper.best()->candidate.T_base_tcp.translation().x(), 0.43, 1e-12);
  EXPECT_FALSE(paper.best()->trajectory_checked);

  options.trajectory_aware = true;
  const GraspSelection aware =
      select_grasp(scene, gripper, chain, {far, near}, options, ik, &context);
  ASSERT_NE(aware.best(), nullptr);
  EXPECT_NEAR(aware.best()->candidate.T_base_tcp.translation().x(), 0.37, 1e-12);
  EXPECT_TRUE(aware.best()->trajectory_feasible);
  EXPECT_TRUE(aware.scored[0].trajectory_checked);
  EXPECT_FALSE(aware.scored[0].trajectory_feasible);
  EXPECT_LT(aware.scored[0].trajectory_feasible_frames, 30);
}

TEST(GraspSelectionOptions, ComeFromTheConfig) {
  const GraspSelectionOptions o = GraspSelectionOptions::from_config(Config());
  EXPECT_TRUE(o.trajectory_aware);
  EXPECT_EQ(o.home_joints.size(), 7);
  Config off;
  off.set("grasp.trajectory_aware=false");
  EXPECT_FALSE(GraspSelectionOptions::from_config(off).trajectory_aware);
  Config bad;
  bad.set("grasp.mask_min_fraction=2");
  EXPECT_THROW(GraspSelectionOptions::from_config(bad), InputError);
}

}  // namespace
}  // namespace gv2r::core
