// End-to-end trials in the twin: the whole pipeline at reduced resolution and frame count, judged
// by the physics state; the filter against a corrupted candidate; depth compensation under a
// calibration residual; and that no ground truth reaches the pipeline.

#include "sim/trial/sim_trial.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "core/common/build_commit.hpp"
#include "core/pipeline/motion_estimator.hpp"

namespace gv2r::sim {
namespace {
namespace fs = std::filesystem;

// Reduced resolution and frames so that one trial takes seconds of CPU. At 320x240 the twin's small
// objects leave the pose of most frames beyond verify.pose_gate's rule (a third of the motion
// tolerance at one sigma); these trials check the pipeline with the paper's verification rules
// alone. The semantic screen is the exact oracle (both error rates 0): these trials check the
// pipeline on chosen seeds, not the screen (at the default rates the pouring seed's clean
// candidate is falsely rejected and a worse one selected).
core::Config ci_config(const std::vector<std::string>& overrides = {}) {
  core::Config config;
  for (const char* s :
       {"sim.image_width=320", "sim.image_height=240", "videogen.frames=40",
        "run.candidates_per_batch=3", "run.candidate_budget=6", "verify.pose_gate=false",
        "videogen.oracle.false_accept_rate=0", "videogen.oracle.false_reject_rate=0"})
    config.set(s);
  for (const std::string& s : overrides) config.set(s);
  return config;
}

SimTrialOutcome trial(const std::string& task, std::uint64_t seed, const core::Config& config,
                      const fs::path& out, bool video = false) {
  static const auto chain =
      core::KinematicChain::from_urdf_file(core::KinematicChain::default_urdf_path());
  static const auto gripper =
      core::GripperModel::from_urdf_file(core::KinematicChain::default_urdf_path());
  auto estimator = core::make_rigid_verification_estimator();
  SimTrialRequest request;
  request.task = task;
  request.seed = seed;
  request.out_dir = out;
  request.write_execution_video = video;
  return run_sim_trial(request, config, *estimator, chain, gripper);
}

std::string describe(const SimTrialOutcome& o) {
  const auto& j = o.trial_json;
  return "failure " + j["failure"].dump() + " (" + j.value("failure_detail", "") + "), task " +
         j["task_check"].dump() + ", candidates " + j["candidates"].dump();
}

fs::path out_dir(const std::string& name) {
  const fs::path dir = fs::path(GV2R_TEST_OUTPUT_DIR) / "sim_trial" / name;
  fs::remove_all(dir);
  return dir;
}

// ---- One trial per task succeeds, judged by the physics state. -------------------------

void expect_success(const std::string& task, std::uint64_t seed,
                    const core::Config& config = ci_config(), double max_rotation_deg = 5.0) {
  const fs::path out = out_dir(task);
  const SimTrialOutcome o = trial(task, seed, config, out, /*video=*/true);
  ASSERT_TRUE(o.result.success) << task << ": " << describe(o);
  const auto& j = o.trial_json;
  EXPECT_TRUE(j["failure"].is_null());
  ASSERT_TRUE(j["task_check"].is_object());
  EXPECT_TRUE(j["task_check"]["success"].get<bool>());
  EXPECT_GE(j["candidates_drawn"].get<int>(), 1);
  EXPECT_FALSE(j["selected"].is_null());
  // Recovered vs true motion of the selected candidate (evaluation only).
  ASSERT_TRUE(j["motion_error"].is_object()) << j.dump();
  std::printf(
      "[%s seed %llu] motion error %.2f deg / %.1f mm (max %.2f deg / %.1f mm), "
      "execution depth-axis error %.1f mm RMS, candidates drawn %d\n",
      task.c_str(), static_cast<unsigned long long>(seed),
      j["motion_error"]["rotation_deg"].get<double>(),
      j["motion_error"]["translation_mm"].get<double>(),
      j["motion_error"]["rotation_deg_max"].get<double>(),
      j["motion_error"]["translation_mm_max"].get<double>(),
      j["execution_error"]["depth_axis_mm"].get<double>(), j["candidates_drawn"].get<int>());
  EXPECT_LT(j["motion_error"]["rotation_deg"].get<double>(), max_rotation_deg);
  EXPECT_LT(j["motion_error"]["translation_mm"].get<double>(), 30.0);
  // The outputs the README promises.
  EXPECT_TRUE(fs::exists(out / "trial.json"));
  EXPECT_TRUE(fs::exists(out / "plan.json"));
  EXPECT_TRUE(fs::exists(out / "observation" / "rgb.png"));
  EXPECT_GT(fs::file_size(out / "execution.mp4"), 1000u);
  for (const char* key : {"video", "anchors", "tracking", "pnp", "grasp", "ik", "execution"})
    EXPECT_GT(j["timings_s"][key].get<double>(), 0.0) << key;
  EXPECT_TRUE(j["config"].is_object());
  // The build that ran it, as --version names it.
  EXPECT_EQ(j["commit"], std::string(core::build_commit()));
  EXPECT_FALSE(std::string(core::build_commit()).empty());
}

}  // namespace
}  // namespace gv2r::sim

namespace gv2r::sim {
namespace {

// Pouring with the built-in tracker on the defaults (the paper's rules, as every CI trial), at
// 480x360 (at 320x240 the cup holds 2 anchors) and the default 60 frames (at the CI's 40 the
// tilt past 90 degrees gets fewer frames). The cup is small in the image (its body about
// 24 x 52 px at 480x360): measured 3.3 deg / 6.5 mm mean at seed 1. Success is the spheres in
// the bowl.
TEST(SimTrial, PouringSucceedsEndToEnd) {
  expect_success("pouring", 1,
                 ci_config({"sim.image_width=480", "sim.image_height=360", "videogen.frames=60"}));
}
TEST(SimTrial, DeliverySucceedsEndToEnd) { expect_success("delivery", 1); }
TEST(SimTrial, SweepingSucceedsEndToEnd) { expect_success("sweeping", 3); }
// The lid is lifted by a top-down friction grasp on its knob, found on the observation: the
// knob's contour against the lid (inside the lid+knob mask) gives the contacts' normals.
TEST(SimTrial, LiftingSucceedsEndToEnd) { expect_success("lifting", 2); }

// ---- The paper's sampling protocol: one candidate at a time until one is accepted. -------

// On the default batch of one, the twin trial stops at its first accepted candidate: the
// selected c<k> is the (k+1)-th drawn and every one before it was screened out or rejected
// (delivery seed 1: c1, the second, where a batch of 3 or 5 would have drawn 3 or 5).
TEST(SimTrial, TheDefaultProtocolStopsAtTheFirstAcceptedCandidate) {
  core::Config config = ci_config({"run.candidate_budget=15"});
  config.set("run.candidates_per_batch=" +
             std::to_string(core::Config().get<int>("run.candidates_per_batch")));
  ASSERT_EQ(config.get<int>("run.candidates_per_batch"), 1);
  const SimTrialOutcome o = trial("delivery", 1, config, out_dir("sequential"));
  const auto& j = o.trial_json;
  ASSERT_FALSE(j["selected"].is_null()) << describe(o);
  const std::string selected = j["selected"];
  const int drawn = j["candidates_drawn"].get<int>();
  std::printf("[sequential] selected %s after %d drawn\n", selected.c_str(), drawn);
  std::string last = "c";  // (built so, not by operator+: GCC 12 warns -Wrestrict on that)
  last += std::to_string(drawn - 1);
  EXPECT_EQ(selected, last);
  ASSERT_EQ(j["candidates"].size(), static_cast<std::size_t>(drawn));
  for (int i = 0; i + 1 < drawn; ++i) {
    const auto& c = j["candidates"][i];
    EXPECT_TRUE(!c["screen_pass"].get<bool>() || !c["accepted"].get<bool>()) << c.dump();
  }
  EXPECT_TRUE(j["candidates"][drawn - 1]["accepted"].get<bool>());
}

// ---- The rigid-geometric filter against strong non-rigid deformation. ------------------

// Every candidate of the batch carries one strong non-rigid warp (or none at all).
std::vector<std::string> nonrigid_only(bool corrupted) {
  std::vector<std::string> s = {
      std::string("videogen.clean_fraction=") + (corrupted ? "0.0" : "1.0"),
      "videogen.max_artifacts=1",
      "videogen.severity_min=0.9",
      "videogen.severity_max=1.0",
      "videogen.artifact_weights.drift=0",
      "videogen.artifact_weights.occlusion=0",
      "videogen.artifact_weights.scale=0",
      "videogen.artifact_weights.shake=0",
      "videogen.artifact_weights.wrong_semantics=0",
      "videogen.artifact_weights.nonrigid=1",
      "run.candidates_per_batch=2",
      "run.candidate_budget=2"};
  return s;
}

// The execution videos (the camera's and the third-person witness's) only look: the physics and
// so every result are the same to the last bit with and without them.
TEST(SimTrial, FilmingTheExecutionChangesNoResult) {
  const fs::path filmed_dir = out_dir("filmed");
  const SimTrialOutcome filmed = trial("lifting", 2, ci_config(), filmed_dir, true);
  const SimTrialOutcome unfilmed = trial("lifting", 2, ci_config(), out_dir("unfilmed"), false);
  ASSERT_TRUE(fs::is_regular_file(filmed_dir / "execution_witness.mp4"));
  for (const char* key : {"success", "selected", "motion_error", "execution_error", "task_check"})
    EXPECT_EQ(filmed.trial_json[key], unfilmed.trial_json[key]) << key;
  EXPECT_EQ(filmed.trial_json["execution"]["joint_states"],
            unfilmed.trial_json["execution"]["joint_states"]);
}

TEST(SimTrial, FilterRejectsNonRigidCandidatesAndAcceptsCleanOnesOfTheSameScene) {
  const SimTrialOutcome corrupted =
      trial("lifting", 3, ci_config(nonrigid_only(true)), out_dir("filter_nonrigid"));
  EXPECT_FALSE(corrupted.result.success);
  EXPECT_TRUE(corrupted.result.failure == core::TrialFailure::no_accepted_candidate ||
              corrupted.result.failure == core::TrialFailure::keypoint_loss)
      << describe(corrupted);
  EXPECT_EQ(corrupted.trial_json["failure"], std::string(to_string(corrupted.result.failure)));
  EXPECT_TRUE(corrupted.trial_json["selected"].is_null());
  for (const auto& c : corrupted.evaluation["candidates"]) {
    EXPECT_FALSE(c["clean"].get<bool>());
    EXPECT_EQ(c["artifacts"][0]["kind"], "nonrigid");
  }
  for (const auto& c : corrupted.trial_json["candidates"]) EXPECT_FALSE(c["accepted"].get<bool>());

  const SimTrialOutcome clean =
      trial("lifting", 3, ci_config(nonrigid_only(false)), out_dir("filter_clean"));
  EXPECT_FALSE(clean.trial_json["selected"].is_null()) << describe(clean);
}

TEST(SimTrial, WithTheFilterOffACorruptedCandidateIsSelected) {
  std::vector<std::string> overrides = nonrigid_only(true);
  overrides.push_back("verify.filter=false");
  const SimTrialOutcome o = trial("lifting", 3, ci_config(overrides), out_dir("filter_off"));
  ASSERT_FALSE(o.trial_json["selected"].is_null()) << describe(o);
  const std::string selected = o.trial_json["selected"];
  for (const auto& c : o.evaluation["candidates"]) {
    if (c["name"] == selected) {
      EXPECT_FALSE(c["clean"].get<bool>());
    }
  }
}

// ---- Bounded depth compensation under an injected calibration residual. -----------------

// What the bounded law controls is the camera-measured depth error of the held object; the
// test asserts that it shrinks and prints, beside it, the TRUE error along the camera axis at
// the anchors' centroid. KNOWN: in this scene the true error does not shrink
// (6.0 mm off vs 7.0 mm on): the anchor-window measurement is biased by the lateral execution
// error (17 mm), so reducing it does not reduce the true depth error.
// The check: under a calibration residual, compensation reduces the TRUE execution
// error along the camera axis (the twin's object pose against the recovered motion, in the
// true camera frame), and the camera-measured error with it.
TEST(SimTrial, DepthCompensationReducesTheExecutionErrorAlongTheCameraAxis) {
  const std::vector<std::string> residual = {"sensor.calibration_residual=true",
                                             "sensor.calibration_translation_m=0.01",
                                             "sensor.calibration_rotation_rad=0.03"};
  auto with = residual, without = residual;
  with.push_back("depth_compensation.enabled=true");
  without.push_back("depth_compensation.enabled=false");
  const SimTrialOutcome on = trial("delivery", 2, ci_config(with), out_dir("compensation_on"));
  const SimTrialOutcome off = trial("delivery", 2, ci_config(without), out_dir("compensation_off"));
  ASSERT_TRUE(on.trial_json["execution_error"].is_object()) << describe(on);
  ASSERT_TRUE(off.trial_json["execution_error"].is_object()) << describe(off);
  const auto& on_e = on.trial_json["execution_error"];
  const auto& off_e = off.trial_json["execution_error"];
  const double measured_on = on_e["camera_depth_error_rms_mm"],
               measured_off = off_e["camera_depth_error_rms_mm"];
  const double true_on = on_e["depth_axis_mm"], true_off = off_e["depth_axis_mm"];
  std::printf(
      "held-object depth error measured by the camera (RMS): compensation on %.2f mm, off "
      "%.2f mm (ratio %.2f); TRUE error along the camera axis (twin): on %.2f mm, off "
      "%.2f mm (ratio %.2f); largest correction %.1f mm\n",
      measured_on, measured_off, measured_on / measured_off, true_on, true_off, true_on / true_off,
      on_e["max_correction_mm"].get<double>());
  EXPECT_TRUE(on_e["compensated"].get<bool>());
  EXPECT_FALSE(off_e["compensated"].get<bool>());
  EXPECT_GT(on_e["measured_samples"].get<int>(), 10);
  EXPECT_GT(on_e["max_correction_mm"].get<double>(), 0.5);
  EXPECT_LT(measured_on, measured_off);
  EXPECT_LT(true_on, 0.95 * true_off);
}

}  // namespace
}  // namespace gv2r::sim
