// The gate on real imagery: a real RGB-D frame re-rendered under known motions
// (core/synthetic/rerender_case.hpp), verified as `genvid2robot verify` does, each accepted
// motion (as handed to Phase 4: filled and smoothed) compared with the truth at every frame.
// The textured plant over 40 frames is the case. With the defaults (conditioning rule on) no
// non-rigid or occluded candidate is accepted; with the paper's rules alone the 1.4x stretch
// is, and so are the approach and the lift beyond the 2 deg / 10 mm tolerance. The plant's
// 21 px tracking windows span leaves up to 7.6 cm apart in depth, whose parallax pulls each
// track off its anchor's point as the plant moves along the rays; the pose spread counts it
// (core/verify/pose_uncertainty.hpp, the anchors' depth spread), and with it the rule accepts
// no motion beyond the tolerance here. It also refuses this case's correct turn (0.7
// tolerances off): a lost trial, where a wrong acceptance would move the arm wrongly.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>

#include "core/config/config.hpp"
#include "core/io/json_file.hpp"
#include "core/io/scene_bundle.hpp"
#include "core/pipeline/verify_run.hpp"
#include "core/synthetic/rerender_case.hpp"
#include "core/verify/motion_smoothing.hpp"
#include "core/verify/pose_uncertainty.hpp"
#include "core/verify/verify_params.hpp"

namespace gv2r::core {
namespace {

namespace fs = std::filesystem;

const fs::path kRealScene = fs::path(GV2R_SHARED_DATA_DIR) / "rigvid-wateringcan" / "scene";

struct Verdicts {
  int accepted = 0;
  int wrong = 0;      ///< accepted with its motion beyond the tolerance at a frame, or not rigid
  int non_rigid = 0;  ///< non-rigid or occluded candidates accepted
  std::string detail;
};

// Verifies every candidate of the case and compares each accepted one with gt.json.
Verdicts verify_against_truth(const RerenderCase& c, const fs::path& out, bool pose_gate,
                              const std::string& fit_mode = "none") {
  Config config;
  config.set(std::string("verify.pose_gate=") + (pose_gate ? "true" : "false"));
  config.set("tracking.fit_mode=" + fit_mode);
  const VerifyParams params = VerifyParams::from_config(config);
  const VerifyRun run =
      run_verify(read_scene_bundle(c.scene_dir), c.candidates_dir, config, VerifyRunOptions{});
  std::map<std::string, nlohmann::json> truth;
  const nlohmann::json gt = read_json_file(out / "gt.json");
  for (const auto& g : gt.at("candidates")) truth[g.at("name").get<std::string>()] = g;
  std::vector<Eigen::Vector3d> points;
  for (const auto& a : run.result.anchors) points.push_back(a.p_camera);
  const Eigen::Vector3d centroid = centroid_of(points);
  Verdicts v;
  for (const auto& candidate : run.result.candidates) {
    if (!candidate.accepted) continue;
    ++v.accepted;
    const auto& g = truth.at(candidate.name);
    // The motion handed to Phase 4 (filled, smoothed), in camera coordinates, against the truth
    // at every frame, in motion tolerances (2 deg / 10 mm).
    double worst = 0.0;
    for (const MotionSample& m :
         selected_motion(candidate, Pose::Identity(), params.smooth_window, params.smooth_order)) {
      const Pose T = pose_from_row_major(
          g.at("frames").at(static_cast<size_t>(m.t)).at("dT_camera").get<std::vector<double>>(),
          "gt.json");
      worst = std::max(worst, motion_distance(m.dT_base, T, centroid, 2.0, 10.0));
    }
    const bool wrong = worst > 1.0 || !g.at("rigid").get<bool>();
    v.wrong += wrong ? 1 : 0;
    v.non_rigid += g.at("rigid").get<bool>() ? 0 : 1;
    v.detail += candidate.name + " worst " + std::to_string(worst) + " tolerances" +
                (wrong ? " WRONG; " : "; ");
  }
  return v;
}

// The textured plant of the real frame, re-rendered (the case's other options at their defaults).
RerenderCaseOptions plant_case() {
  RerenderCaseOptions options;
  options.scene_dir = kRealScene;
  options.object = "plant";
  return options;
}

TEST(RealFrameGate, TheConditioningRuleRefusesThePlantsNonRigidCandidates) {
  if (!fs::exists(kRealScene))
    GTEST_SKIP() << "the real frame rigvid-wateringcan/scene is not in GV2R_SHARED_DATA_DIR ("
                 << GV2R_SHARED_DATA_DIR << ")";
  const fs::path out = fs::path(GV2R_TEST_OUTPUT_DIR) / "real_frame_gate_plant";
  RerenderCaseOptions options = plant_case();
  options.frames = 40;
  options.kinds = {"lift", "turn", "approach", "stretch", "bend", "occluded"};
  const RerenderCase c = write_rerender_case(out, options);
  const Verdicts gated = verify_against_truth(c, out, true);
  const Verdicts ungated = verify_against_truth(c, out, false);
  EXPECT_EQ(gated.non_rigid, 0) << gated.detail;
  EXPECT_GT(ungated.non_rigid, 0) << "the case no longer needs the rule: " << ungated.detail;
  EXPECT_EQ(gated.wrong, 0) << gated.detail;
  std::cout << "[plant, 40 frames] pose gate on: " << gated.accepted << " accepted, " << gated.wrong
            << " wrong (" << gated.detail << "); off: " << ungated.accepted << " accepted, "
            << ungated.wrong << " wrong (" << ungated.detail << ")\n";
}

// The plant approaching the camera in a video at twice the observation's resolution (60
// frames): without the anchors' depth spread in the pose spread, its rotation drifts to 2.9 deg
// off while every frame's residual-based spread stays under the rule. It must not be accepted
// beyond the tolerance.
TEST(RealFrameGate, ThePlantApproachingInAVideoAtTwiceTheResolutionIsNotAcceptedWrongly) {
  if (!fs::exists(kRealScene))
    GTEST_SKIP() << "the real frame rigvid-wateringcan/scene is not in GV2R_SHARED_DATA_DIR ("
                 << GV2R_SHARED_DATA_DIR << ")";
  const fs::path out = fs::path(GV2R_TEST_OUTPUT_DIR) / "real_frame_gate_plant_2x";
  RerenderCaseOptions options = plant_case();
  options.candidate_scale = 2;
  options.kinds = {"approach"};
  const RerenderCase c = write_rerender_case(out, options);
  const Verdicts v = verify_against_truth(c, out, true);
  EXPECT_EQ(v.wrong, 0) << v.detail;
}

// A 4:3 video framed as a centred cut of the 16:9 camera view, read with fit_mode=crop as if it
// showed the whole view: every frame is another view than O0's (about 100 mm off). Tracking
// into frame 0 loses the anchors, so the jump lies before the first valid frame; the gate must
// still accept none of these motions.
TEST(RealFrameGate, AVideoFramedAsACropOfTheViewIsNeverAcceptedAsTheMotion) {
  if (!fs::exists(kRealScene))
    GTEST_SKIP() << "the real frame rigvid-wateringcan/scene is not in GV2R_SHARED_DATA_DIR ("
                 << GV2R_SHARED_DATA_DIR << ")";
  const fs::path out = fs::path(GV2R_TEST_OUTPUT_DIR) / "real_frame_gate_plant_crop";
  RerenderCaseOptions options = plant_case();
  options.frames = 40;
  options.aspect_width = 4;
  options.aspect_height = 3;
  options.framing = AspectFraming::crop;
  options.kinds = {"turn", "lift"};
  const RerenderCase c = write_rerender_case(out, options);
  const Verdicts v = verify_against_truth(c, out, true, "crop");
  EXPECT_EQ(v.wrong, 0) << v.detail;
}

}  // namespace
}  // namespace gv2r::core
