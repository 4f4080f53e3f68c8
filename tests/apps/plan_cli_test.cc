// `plan` through the real binary on a synthetic scene bundle and a constructed result.json.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <tuple>

#include "core/io/json_file.hpp"
#include "core/io/npy.hpp"
#include "core/kinematics/kinematic_chain.hpp"
#include "tests/fixtures/cli.hpp"
#include "tests/fixtures/motions.hpp"
#include "tests/fixtures/synthetic_rgbd.hpp"
#include "tests/fixtures/vendor_urdf.hpp"

namespace {
namespace fs = std::filesystem;
using namespace gv2r;

using fixtures::CliResult;
using fixtures::run_cli;

// A candidate as verify writes it: `frames` frames, all valid (accepted) or all invalid.
core::CandidateResult candidate(const std::string& name, int frames, bool accepted) {
  core::CandidateResult c;
  c.name = name;
  c.accepted = accepted;
  if (!accepted) c.reject_reason = "no valid frame";
  for (int t = 0; t < frames; ++t) {
    core::FrameEstimate f;
    f.t = t;
    f.valid = accepted;
    f.inliers = accepted ? 12 : 0;
    f.reprojection_error_px = accepted ? 1.5 : 0.0;
    c.frames.push_back(f);
  }
  return c;
}

class PlanCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = fs::path(GV2R_TEST_OUTPUT_DIR) / ("plan_cli" + std::to_string(getpid()));
    fs::remove_all(root_);
    core::write_scene_bundle(root_ / "scene",
                             fixtures::render_on_table(fixtures::Box{}, fixtures::default_camera(),
                                                       fixtures::vga_intrinsics()));
    core::VerificationResult result;
    result.candidates = {candidate("c0", 30, true), candidate("c1", 30, false)};
    result.selected = "c0";
    result.motion = fixtures::lift_and_tilt(30, Eigen::Vector3d(0.4, 0.0, 0.04), 0.1, 0.6);
    core::write_json_file(root_ / "result.json", core::to_json(result));
    core::VerificationResult far = result;
    for (size_t k = 15; k < far.motion.size(); ++k)
      far.motion[k].dT_base.pretranslate(Eigen::Vector3d(0.8, 0.0, 0.0));
    core::write_json_file(root_ / "far.json", core::to_json(far));
    // A translation no arm reaches (and whose squared norm overflows a double).
    core::VerificationResult huge = result;
    for (size_t k = 15; k < huge.motion.size(); ++k)
      huge.motion[k].dT_base.pretranslate(Eigen::Vector3d(1e200, 0.0, 0.0));
    core::write_json_file(root_ / "huge.json", core::to_json(huge));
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
  EXPECT_GT(j.at("joint_trajectory").at("points").size(), 30u);
  EXPECT_TRUE(fs::exists(root_ / "out" / "config.yaml"));
}

// RealMan's arm-only URDF plans with the project's gripper (robot.gripper_urdf): the same
// TCP trajectory as the project's model; without a gripper it is bad input naming the link.
TEST_F(PlanCli, PlansWithAVendorArmUrdfAndTheProjectsGripper) {
  const fs::path urdf = root_ / "rm_75.urdf";
  std::ofstream(urdf) << fixtures::vendor_style_rm75_urdf();
  const std::string gripper =
      " --set robot.gripper_urdf=" + core::KinematicChain::default_urdf_path().string();
  CliResult r = run_cli(plan("result.json", "--urdf " + urdf.string() + gripper));
  ASSERT_EQ(r.exit_code, 0) << r.output();
  const auto vendor = core::read_json_file(root_ / "out" / "plan.json").at("tcp_trajectory");
  r = run_cli(plan("result.json"));
  ASSERT_EQ(r.exit_code, 0) << r.output();
  const auto project = core::read_json_file(root_ / "out" / "plan.json").at("tcp_trajectory");
  ASSERT_EQ(vendor.size(), project.size());
  for (size_t k = 0; k < vendor.size(); ++k)
    for (size_t i = 0; i < 16; ++i)
      EXPECT_NEAR(vendor[k].at("T_base_tcp")[i].get<double>(),
                  project[k].at("T_base_tcp")[i].get<double>(), 1e-6);
  r = run_cli(plan("result.json", "--urdf " + urdf.string()));
  EXPECT_EQ(r.exit_code, 2) << r.output();
  EXPECT_NE(r.err.find("link 'link_7' not found"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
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

TEST_F(PlanCli, AnUnreachableTranslationIsNotIkFeasible) {
  const CliResult r = run_cli(plan("huge.json"));
  EXPECT_EQ(r.exit_code, 3) << r.output();
  EXPECT_NE(r.output().find("workspace_limit"), std::string::npos) << r.output();
  EXPECT_EQ(r.output().find("30/30 frames IK-feasible"), std::string::npos) << r.output();
  const auto j = core::read_json_file(root_ / "out" / "plan.json");
  const auto& frame = j.at("frames").at(20);
  EXPECT_FALSE(frame.at("feasible").get<bool>());
  EXPECT_NE(frame.at("causes").dump().find("beyond the arm's reach"), std::string::npos)
      << frame.dump();
}

// An edited or stale result.json must not walk past the acceptance gate: each case is exit 2
// with one line naming the file and what is wrong, and no plan is written.
TEST_F(PlanCli, AResultTheGateDoesNotAcceptIsRefused) {
  const auto valid = core::read_json_file(root_ / "result.json");
  using Edit = std::function<void(nlohmann::json&)>;
  const std::vector<std::tuple<std::string, Edit, std::string>> cases = {
      {"rejected", [](auto& j) { j["selected"] = "c1"; }, "which verification rejected"},
      {"missing", [](auto& j) { j["selected"] = "c7"; }, "not among the candidates (c0, c1)"},
      {"edited_accepted",
       [](auto& j) {
         j["candidates"][1]["accepted"] = true;
         j["selected"] = "c1";
       },
       "does not pass the acceptance gate with its frames: no valid frame"},
      {"teleported",
       [](auto& j) {
         j["anchors"] = nlohmann::json::array(
             {{{"id", 0}, {"part", "body"}, {"p_camera", {0.0, 0.0, 0.6}}, {"uv", {320, 240}}},
              {{"id", 1}, {"part", "body"}, {"p_camera", {0.05, 0.0, 0.6}}, {"uv", {370, 240}}}});
         for (int t = 15; t < 30; ++t) j["candidates"][0]["frames"][t]["dT_camera"][3] = 0.1;
       },
       "selected candidate 'c0': the motion jumps between frames 14 and 15: 100 mm per frame"},
      {"unverified",
       [](auto& j) {
         for (auto& m : j["motion"]) m["verified"] = false;
       },
       "0 of 30 motion frames verified"},
      {"reversed",
       [](auto& j) {
         for (size_t k = 0; k < j["motion"].size(); ++k) j["motion"][k]["t"] = 29 - k;
       },
       "t must be >= 0 and strictly increasing"},
      {"equal",
       [](auto& j) {
         for (auto& m : j["motion"]) m["t"] = 3;
       },
       "t must be >= 0 and strictly increasing"},
      {"negative", [](auto& j) { j["motion"][4]["t"] = -4; },
       "motion[4].t = -4 must be an integer in 0..2147483647"},
      {"huge_t", [](auto& j) { j["motion"][29]["t"] = uint64_t{1} << 40; },
       "motion[29].t = 1099511627776 must be an integer"},
      {"beyond_frames", [](auto& j) { j["motion"][29]["t"] = 40; },
       "candidate 'c0' has no frame with this t (30 frames)"},
  };
  for (const auto& [name, edit, expected] : cases) {
    nlohmann::json edited = valid;
    edit(edited);
    core::write_json_file(root_ / (name + ".json"), edited);
    const fs::path out = root_ / ("refused_" + name);
    const CliResult r = run_cli("plan --scene " + (root_ / "scene").string() + " --verification " +
                                (root_ / (name + ".json")).string() + " --out " + out.string());
    EXPECT_EQ(r.exit_code, 2) << name << ": " << r.output();
    EXPECT_NE(r.err.find((root_ / (name + ".json")).string()), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(expected), std::string::npos) << name << ": " << r.err;
    EXPECT_EQ(std::ranges::count(r.err, '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(out / "plan.json")) << name;
  }
}

TEST_F(PlanCli, ANumberBeyondDoubleInResultJsonIsBadInput) {
  std::string text = core::read_json_file(root_ / "result.json").dump();
  const std::string key = "\"e_mean\":";
  const size_t start = text.find(key) + key.size();
  text.replace(start, text.find(',', start) - start, "1e999");
  std::ofstream(root_ / "overflow.json") << text;
  const CliResult r = run_cli(plan("overflow.json"));
  EXPECT_EQ(r.exit_code, 2) << r.output();
  EXPECT_NE(r.err.find("overflow.json: not valid JSON"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("number overflow parsing '1e999'"), std::string::npos) << r.err;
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
