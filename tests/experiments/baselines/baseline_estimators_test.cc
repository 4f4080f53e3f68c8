// The reproduced-style baselines end to end on synthetic candidates with known truth: the
// textured box moved rigidly (and non-rigidly), rendered to frame folders, with an estimated
// depth video that is the true depth under a known affine map plus noise.
#include "experiments/baselines/baseline_estimators.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <iostream>

#include "core/common/error.hpp"
#include "core/config/config.hpp"
#include "core/pipeline/verify_run.hpp"
#include "core/tracking/tracking_params.hpp"
#include "experiments/baselines/depth_alignment.hpp"
#include "experiments/baselines/depth_video.hpp"
#include "experiments/baselines/rekep_style.hpp"
#include "tests/experiments/baseline_fixture.hpp"

namespace gv2r::exp {
namespace {
namespace fs = std::filesystem;
using testing::BaselineCase;
using testing::MonoDepthModel;

constexpr int kFrames = 40;

class BaselineEstimators : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // ctest runs tests as parallel processes: one folder per process.
    const fs::path dir = fs::path(GV2R_TEST_OUTPUT_DIR) / ("baselines" + std::to_string(getpid()));
    fs::remove_all(dir);
    case_ = new BaselineCase(testing::make_baseline_case(dir, kFrames));
    const core::TexturedBoxScene scene = testing::baseline_box_scene();
    rigid_ = testing::write_baseline_candidate(dir, "rigid", scene, case_->true_dT_camera, model_);
    MonoDepthModel other = model_;  // another video, another unknown map
    other.a = 0.9;
    other.b = 0.4;
    other.seed = 12;
    nonrigid_ =
        testing::write_baseline_candidate(dir, "nonrigid", scene, case_->true_dT_camera, other);
  }
  static void TearDownTestSuite() {
    fs::remove_all(case_->dir);
    delete case_;
  }

  static core::VerifyRun run(const std::string& method,
                             const std::vector<core::CandidateVideo>& batch,
                             const core::Config& config = core::Config()) {
    return make_baseline_estimator(method)->estimate(case_->observation, batch, config, {});
  }

  static inline MonoDepthModel model_;
  static inline BaselineCase* case_ = nullptr;
  static inline core::CandidateVideo rigid_, nonrigid_;
};

TEST_F(BaselineEstimators, LookupByMethodName) {
  EXPECT_EQ(baseline_method_names(),
            (std::vector<std::string>{"novaflow_style", "rekep_style", "rigvid_style"}));
  for (const auto& name : baseline_method_names()) {
    EXPECT_TRUE(is_baseline_method(name));
    EXPECT_EQ(make_baseline_estimator(name)->method(), name);
  }
  EXPECT_FALSE(is_baseline_method("genvid2robot"));
  try {
    make_baseline_estimator("avdc_style");
    FAIL() << "no InputError";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("avdc_style"), std::string::npos) << e.what();
  }
}

TEST_F(BaselineEstimators, AffineAlignmentRecoversTheDepthMap) {
  // RIGVid's ONE fit on the 21 x 21 window at the mask median of frame 0:
  // metres = alpha e + beta with e = a d + b, so alpha = 1 / a and beta = -b / a.
  const DepthVideo depth(rigid_.mono_depth, {320, 240}, model_.png_scale);
  const cv::Mat mask = case_->observation.object_mask();
  const auto map = fit_affine_depth(depth.frame(0), case_->observation.depth_m, mask,
                                    mask_median_pixel(mask), 21, 20);
  ASSERT_TRUE(map.has_value());
  const double a = 1.0 / map->alpha, b = -map->beta / map->alpha;
  std::cout << "[affine alignment] a = " << a << " (true " << model_.a << "), b = " << b
            << " (true " << model_.b << "), " << map->pixels << " pixels\n";
  EXPECT_NEAR(a, model_.a, 0.05 * model_.a);
  EXPECT_NEAR(b, model_.b, 0.04);
  EXPECT_GE(map->pixels, 200);
}

TEST_F(BaselineEstimators, RigvidStyleRecoversTheRigidMotion) {
  const core::VerifyRun run_result = run("rigvid_style", {rigid_});
  ASSERT_EQ(run_result.result.selected.value_or(""), "rigid");
  ASSERT_EQ(run_result.result.motion.size(), static_cast<size_t>(kFrames));
  const auto& candidate = run_result.result.candidates.front();
  EXPECT_TRUE(candidate.accepted);
  EXPECT_GE(candidate.r_valid, 0.9);
  const auto error = testing::motion_error(run_result.result.motion, *case_);
  std::cout << "[rigvid_style, rigid, 40 deg] worst rotation " << error.worst_deg
            << " deg, worst box centre " << error.worst_mm << " mm\n";
  EXPECT_LT(error.worst_deg, 4.0);
  EXPECT_LT(error.worst_mm, 15.0);
}

TEST_F(BaselineEstimators, NovaflowStyleRecoversTheRigidMotion) {
  const core::VerifyRun run_result = run("novaflow_style", {rigid_});
  ASSERT_EQ(run_result.result.selected.value_or(""), "rigid");
  ASSERT_EQ(run_result.result.motion.size(), static_cast<size_t>(kFrames));
  EXPECT_GT(run_result.result.anchors.size(), 100u);  // dense points over the mask
  const auto error = testing::motion_error(run_result.result.motion, *case_);
  std::cout << "[novaflow_style, rigid, 40 deg] worst rotation " << error.worst_deg
            << " deg, worst box centre " << error.worst_mm << " mm\n";
  // Measured: 33 deg worst rotation, 20 mm box centre. The error is the dense tracker's, not
  // the median scale's (the same with b = 0): chained DIS flow on this small 320x240 box
  // drifts and some of the points slide onto the wall, which plain Kabsch without a gate takes
  // at full weight. NovaFlow's TAPIP3D is a 3D tracker and would drift less: this bound records
  // the stand-in's behaviour, it is not a claim about NovaFlow.
  EXPECT_LT(error.worst_deg, 40.0);
  EXPECT_LT(error.worst_mm, 25.0);
}

TEST_F(BaselineEstimators, RekepStyleMatchesAtSubgoalsAndInterpolatesBetween) {
  const core::VerifyRun run_result = run("rekep_style", {rigid_});
  ASSERT_EQ(run_result.result.selected.value_or(""), "rigid");
  ASSERT_EQ(run_result.result.motion.size(), static_cast<size_t>(kFrames));
  const std::vector<int> subgoals = subgoal_frames(kFrames, 1);
  ASSERT_EQ(subgoals, (std::vector<int>{20, 39}));
  for (const auto& sample : run_result.result.motion)
    EXPECT_EQ(sample.verified, sample.t == 0 || sample.t == 20 || sample.t == 39) << sample.t;
  const auto at_subgoals = testing::motion_error(run_result.result.motion, *case_, subgoals);
  const auto everywhere = testing::motion_error(run_result.result.motion, *case_);
  std::cout << "[rekep_style, rigid, 40 deg] at subgoals " << at_subgoals.worst_deg << " deg, "
            << at_subgoals.worst_mm << " mm; everywhere " << everywhere.worst_deg << " deg, "
            << everywhere.worst_mm << " mm\n";
  EXPECT_LT(at_subgoals.worst_deg, 3.0);
  EXPECT_LT(at_subgoals.worst_mm, 15.0);
  // Between subgoals the eased motion is replaced by a geodesic at constant speed.
  EXPECT_LT(everywhere.worst_deg, 12.0);
  EXPECT_LT(everywhere.worst_mm, 40.0);
  EXPECT_GT(everywhere.worst_deg, at_subgoals.worst_deg);
}

TEST_F(BaselineEstimators, MissingMonoDepthIsBadInputForTheDepthMethods) {
  core::CandidateVideo no_depth = rigid_;
  no_depth.mono_depth.clear();
  for (const char* method : {"rigvid_style", "novaflow_style"}) {
    try {
      run(method, {no_depth});
      FAIL() << method << ": no InputError";
    } catch (const core::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("mono_depth"), std::string::npos) << e.what();
    }
  }
  core::CandidateVideo missing_folder = rigid_;
  missing_folder.mono_depth = case_->dir / "does_not_exist";
  EXPECT_THROW(run("rigvid_style", {missing_folder}), core::InputError);
  // ReKep-style uses the real first-frame depth only.
  EXPECT_EQ(run("rekep_style", {no_depth}).result.selected.value_or(""), "rigid");
}

TEST_F(BaselineEstimators, BadConfigValuesAreInputErrors) {
  core::Config config;
  config.set("baselines.rigvid.min_valid_fraction=0");
  EXPECT_THROW(run("rigvid_style", {rigid_}, config), core::InputError);
  core::Config scale;
  scale.set("baselines.mono_depth_png_scale=-1");
  EXPECT_THROW(run("novaflow_style", {rigid_}, scale), core::InputError);
}

TEST_F(BaselineEstimators, WithoutARigidGateTheBaselinesTakeANonRigidCandidate) {
  // The mechanism the paper relies on: the same batch, non-rigid candidate first.
  const std::vector<core::CandidateVideo> batch{nonrigid_, rigid_};
  for (const auto& method : baseline_method_names()) {
    const core::VerifyRun run_result = run(method, batch);
    EXPECT_EQ(run_result.result.selected.value_or(""), "nonrigid")
        << method << ": " << run_result.result.candidates[0].reject_reason.value_or("");
    EXPECT_EQ(run_result.result.motion.size(), static_cast<size_t>(kFrames)) << method;
  }
  // GenVid2Robot's rigid-geometric verification rejects it and selects the rigid one.
  const core::TrackingParams tracking = core::TrackingParams::from_config(core::Config());
  const core::VerifyRun verified =
      core::run_verify(case_->observation, batch.size(),
                       [&](size_t i) {
                         return core::VideoSource(batch[i].video, {320, 240}, tracking.fit_mode,
                                                  tracking.aspect_tolerance);
                       },
                       core::Config(), {});
  ASSERT_EQ(verified.result.candidates.size(), 2u);
  EXPECT_FALSE(verified.result.candidates[0].accepted);
  EXPECT_EQ(verified.result.selected.value_or(""), "rigid");
}

}  // namespace
}  // namespace gv2r::exp
