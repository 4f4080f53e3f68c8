// `plan` through the real binary on a synthetic scene bundle and a constructed result.json.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "core/io/json_file.hpp"
#include "core/io/npy.hpp"
#include "tests/fixtures/cli.hpp"
#include "tests/fixtures/motions.hpp"
#include "tests/fixtures/synthetic_rgbd.hpp"

namespace {
namespace fs = std::filesystem;
using namespace gv2r;

using fixtures::CliResult;
using fixtures::run_cli;

class PlanCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = fs::path(GV2R_TEST_OUTPUT_DIR) / ("plan_cli" + std::to_string(getpid()));
    fs::remove_all(root_);
    core::write_scene_bundle(root_ / "scene",
                             fixtures::render_on_table(fixtures::Box{}, fixtures::default_camera(),
                                                       fixtures::vga_intrinsics()));
    core::VerificationResult result;
    result.selected = "c0";
    result.motion = fixtures::lift_and_tilt(30, Eigen::Vector3d(0.4, 0.0, 0.04), 0.1, 0.6);
    core::write_json_file(root_ / "result.json", core::to_json(result));
    core::VerificationResult far = result;
    for (size_t k = 15; k < far.motion.size(); ++k)
      far.motion[k].dT_base.pretranslate(Eigen::Vector3d(0.8, 0.0, 0.0));
    core::write_json_file(root_ / "far.json", core::to_json(far));
    core::VerificationResult none;
    core::write_json_file(root_ / "none.json", core::to_json(none));
  }
  static void TearDownTestSuite() { fs::remove_all(root_); }
  static std::string plan(const std::string& verification, const std::string& extra = "") {
    return "plan --scene " + (root_ / "scene").string() + " --verification " +
           (root_ / verification).string() + " --out " + (root_ / "out").string() + " " + extra;
  }
  static fs::path root_;
};
fs::path PlanCli::root_;

TEST_F(PlanCli, WritesAFeasiblePlan) {
  const CliResult r = run_cli(plan("result.json"));
  ASSERT_EQ(r.exit_code, 0) << r.output();
  EXPECT_NE(r.output().find("plan: feasible"), std::string::npos) << r.output();
  const auto j = core::read_json_file(root_ / "out" / "plan.json");
  EXPECT_TRUE(j.at("feasible").get<bool>());
  EXPECT_EQ(j.at("tcp_trajectory").size(), 30u);
  EXPECT_GT(j.at("joint_trajectory").at("time_s").size(), 30u);
  EXPECT_TRUE(fs::exists(root_ / "out" / "config.yaml"));
}

TEST_F(PlanCli, InfeasibleOrEmptyVerificationIsExitThree) {
  CliResult r = run_cli(plan("far.json"));
  EXPECT_EQ(r.exit_code, 3) << r.output();
  EXPECT_NE(r.output().find("workspace_limit"), std::string::npos) << r.output();
  EXPECT_FALSE(core::read_json_file(root_ / "out" / "plan.json").at("infeasible_frames").empty());
  r = run_cli(plan("none.json"));
  EXPECT_EQ(r.exit_code, 3) << r.output();
  EXPECT_NE(r.output().find("no_accepted_candidate"), std::string::npos) << r.output();
}

TEST_F(PlanCli, ReadsAnyGraspCandidates) {
  // One graspnetAPI grasp in the camera frame: approach straight down onto the box top,
  // closing across its narrow side, fingertips 1.5 cm below the top face.
  const core::Pose T_camera_base = fixtures::default_camera().inverse();
  Eigen::Matrix3d R_base;
  R_base.col(0) = Eigen::Vector3d(0, 0, -1);  // approach
  R_base.col(1) = Eigen::Vector3d(0, 1, 0);   // closing
  R_base.col(2) = R_base.col(0).cross(R_base.col(1));
  const Eigen::Matrix3d R = T_camera_base.linear() * R_base;
  const Eigen::Vector3d t = T_camera_base * Eigen::Vector3d(0.4, 0.0, 0.08);
  core::NpyArray grasps{{1, 17}, {0.8, 0.05, 0.02, 0.015}};
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) grasps.values.push_back(R(i, k));
  grasps.values.insert(grasps.values.end(), {t.x(), t.y(), t.z(), 0.0});
  core::write_npy(root_ / "grasps.npy", grasps);
  const CliResult r = run_cli(plan("result.json", "--grasps " + (root_ / "grasps.npy").string()));
  ASSERT_EQ(r.exit_code, 0) << r.output();
  const auto j = core::read_json_file(root_ / "out" / "plan.json");
  EXPECT_EQ(j.at("grasp").at("source"), "anygrasp");
  EXPECT_EQ(j.at("grasp_candidates").at("total"), 1);
}

TEST_F(PlanCli, BadInputIsExitTwoWithOneLine) {
  core::write_npy(root_ / "bad.npy", core::NpyArray{{2, 16}, std::vector<double>(32, 0.0)});
  CliResult r = run_cli(plan("result.json", "--grasps " + (root_ / "bad.npy").string()));
  EXPECT_EQ(r.exit_code, 2) << r.output();
  EXPECT_NE(r.output().find("bad.npy"), std::string::npos) << r.output();
  EXPECT_NE(r.output().find("N x 17"), std::string::npos) << r.output();
  EXPECT_EQ(std::ranges::count(r.output(), '\n'), 1) << r.output();
  r = run_cli(plan("missing.json"));
  EXPECT_EQ(r.exit_code, 2) << r.output();
  EXPECT_NE(r.output().find("missing.json"), std::string::npos) << r.output();
  r = run_cli(plan("result.json", "--set trajectory.velocity_scale=2"));
  EXPECT_EQ(r.exit_code, 2) << r.output();
  EXPECT_NE(r.output().find("trajectory.velocity_scale"), std::string::npos) << r.output();
}

}  // namespace

// `plan --candidates DIR` runs verify first: on the synthetic case (`synth`) it selects the
// rigid candidate and plans from it; --verification and --candidates exclude each other.
TEST(PlanCliCandidates, RunsVerifyOnTheCandidatesAndPlansFromTheSelection) {
  const fs::path root =
      fs::path(GV2R_TEST_OUTPUT_DIR) / ("plan_cli_candidates" + std::to_string(getpid()));
  fs::remove_all(root);
  CliResult r =
      run_cli("synth --out " + (root / "case").string() + " --width 320 --height 240 --frames 30");
  ASSERT_EQ(r.exit_code, 0) << r.output();
  r = run_cli("plan --scene " + (root / "case" / "scene").string() + " --candidates " +
              (root / "case" / "candidates").string() + " --out " + (root / "out").string());
  ASSERT_TRUE(r.exit_code == 0 || r.exit_code == 3) << r.output();
  EXPECT_NE(r.output().find("verify: selected rigid"), std::string::npos) << r.output();
  EXPECT_TRUE(fs::exists(root / "out" / "verify" / "result.json"));
  EXPECT_TRUE(fs::exists(root / "out" / "plan.json"));
  r = run_cli("plan --scene " + (root / "case" / "scene").string() + " --candidates " +
              (root / "case" / "candidates").string() + " --verification x.json --out " +
              (root / "out2").string());
  EXPECT_EQ(r.exit_code, 2) << r.output();
  r = run_cli("plan --scene " + (root / "case" / "scene").string() + " --out " +
              (root / "out3").string());
  EXPECT_EQ(r.exit_code, 2) << r.output();
  EXPECT_NE(r.output().find("--verification FILE or --candidates DIR"), std::string::npos);
  fs::remove_all(root);
}
