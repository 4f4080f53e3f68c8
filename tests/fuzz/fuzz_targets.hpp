#pragma once
// What each fuzz case runs in its child, the way the commands run it: verify (scene bundle,
// candidate videos and frame folders, external tracks), plan (result.json), config files
// (`--config`) and experiment definitions. Each returns the exit code the command would give
// for a result (0, or 3 when nothing is accepted / feasible) and 6 when an accepted motion is
// further from the truth than the gate's tolerance. Header-only.

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "core/common/error.hpp"
#include "core/config/config.hpp"
#include "core/io/scene_bundle.hpp"
#include "core/kinematics/gripper_model.hpp"
#include "core/kinematics/ik_solver.hpp"
#include "core/kinematics/kinematic_chain.hpp"
#include "core/pipeline/config_check.hpp"
#include "core/pipeline/plan.hpp"
#include "core/pipeline/verification_gate.hpp"
#include "core/pipeline/verify_run.hpp"
#include "core/verify/verify_params.hpp"
#include "experiments/definition.hpp"
#include "tests/fixtures/cli.hpp"

namespace gv2r::fuzz {

/// What an accepted motion is compared with: the true motion per frame and the point whose
/// displacement is measured (the anchors' centroid, base frame). Empty `dT_base`: no truth.
struct Truth {
  std::vector<core::Pose> dT_base;
  Eigen::Vector3d point_base = Eigen::Vector3d::Zero();
};

/// 0 when every motion sample is within the gate's tolerance of the truth (rotation, and the
/// displacement of the truth's point), else 6.
inline int compare_with_truth(const core::VerificationResult& result, const Truth& truth,
                              const core::VerifyParams& params, std::string& message) {
  for (const core::MotionSample& sample : result.motion) {
    if (sample.t < 0 || static_cast<size_t>(sample.t) >= truth.dT_base.size()) {
      message = "motion sample t=" + std::to_string(sample.t) + " beyond the video";
      return 6;
    }
    const core::Pose& expected = truth.dT_base[static_cast<size_t>(sample.t)];
    const double deg = core::rotation_distance(sample.dT_base, expected) * 180.0 / M_PI;
    const double mm =
        (sample.dT_base * truth.point_base - expected * truth.point_base).norm() * 1000.0;
    if (deg > params.motion_tolerance_deg || mm > params.motion_tolerance_mm) {
      message = *result.selected + " accepted, frame " + std::to_string(sample.t) + " is " +
                std::to_string(deg) + " deg / " + std::to_string(mm) + " mm from the truth";
      return 6;
    }
  }
  return 0;
}

/// `genvid2robot verify` on the case folder (with --tracks when `tracks`); no truth =
/// the mutation changed the geometry the truth is expressed in (camera.json), no comparison.
inline int verify_case(const std::filesystem::path& root, bool tracks, const Truth& truth,
                       std::string& message) {
  const core::Config config;
  const core::SceneBundle scene = core::read_scene_bundle(root / "scene");
  core::VerifyRunOptions options;
  options.write_overlays = false;
  if (tracks) options.tracks_dir = root / "tracks";
  const auto run = core::run_verify(scene, root / "candidates", config, options);
  if (!run.result.selected) return 3;
  if (truth.dT_base.empty()) return 0;
  return compare_with_truth(
      run.result, truth,
      core::VerifyParams::from_config(config).at_image_width(scene.intrinsics.width), message);
}

/// `genvid2robot plan --verification result.json`.
inline int plan_case(const std::filesystem::path& root, std::string&) {
  const core::Config config;
  const core::SceneBundle scene = core::read_scene_bundle(root / "scene");
  const auto verification = core::read_verification_for_planning(
      root / "result.json",
      core::VerifyParams::from_config(config).at_image_width(scene.intrinsics.width));
  static const auto chain =
      core::KinematicChain::from_urdf_file(core::KinematicChain::default_urdf_path());
  static const auto gripper =
      core::GripperModel::from_urdf_file(core::KinematicChain::default_urdf_path());
  const core::Plan plan = core::make_plan(scene, verification, config, chain, gripper);
  return plan.feasible ? 0 : 3;
}

/// `--config FILE`: merged, range-checked and read by the parameter structs.
inline int config_case(const std::filesystem::path& file, std::string&) {
  core::Config config;
  config.merge_file(file);
  core::check_config(config);
  core::VerifyParams::from_config(config);
  core::IkOptions::from_config(config);
  core::ToolFrame::from_config(config);
  return 0;
}

/// `genvid2robot experiment FILE` up to the trials: the definition parsed and checked.
inline int experiment_case(const std::filesystem::path& file, std::string&) {
  exp::read_definition_file(file, exp::DefinitionChecks{nullptr, true});
  return 0;
}

}  // namespace gv2r::fuzz
