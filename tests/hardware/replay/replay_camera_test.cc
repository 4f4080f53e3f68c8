#include "hardware/replay/replay_camera.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "core/common/error.hpp"
#include "tests/common/shared_data.hpp"

namespace gv2r::hw::replay {
namespace {
namespace fs = std::filesystem;

const fs::path kRealScene = fs::path(GV2R_SHARED_DATA_DIR) / "rigvid-wateringcan" / "scene";

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::path(GV2R_TEST_OUTPUT_DIR) / "replay" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string error_of(const fs::path& source) {
  try {
    ReplayCamera camera(source);
    camera.capture();
    camera.capture();
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ReplayCamera, ServesTheRealBundleRepeatedly) {
  GV2R_SKIP_WITHOUT_SHARED_DATA();
  ReplayCamera camera(kRealScene);
  const core::SceneBundle bundle = core::read_scene_bundle(kRealScene);
  EXPECT_EQ(camera.intrinsics().width, 1280);
  EXPECT_EQ(camera.intrinsics().height, 720);
  EXPECT_NEAR(camera.intrinsics().fx, 748.421326, 1e-6);
  EXPECT_NEAR(camera.T_base_camera().translation().x(), -0.9, 1e-12);
  for (int k = 0; k < 3; ++k) {
    const RgbdFrame frame = camera.capture();
    EXPECT_NEAR(frame.stamp_s, k / 30.0, 1e-12);
    ASSERT_EQ(frame.rgb.type(), CV_8UC3);
    ASSERT_EQ(frame.depth_m.type(), CV_32F);
    EXPECT_EQ(cv::norm(frame.rgb, bundle.rgb, cv::NORM_INF), 0.0);
    EXPECT_EQ(cv::norm(frame.depth_m, bundle.depth_m, cv::NORM_INF), 0.0);
  }
}

// A small synthetic bundle (32 x 24) whose depth is `depth_m` everywhere.
core::SceneBundle small_bundle(float depth_m) {
  core::SceneBundle bundle;
  bundle.rgb = cv::Mat(24, 32, CV_8UC3, cv::Scalar(10, 20, 30));
  bundle.depth_m = cv::Mat(24, 32, CV_32F, cv::Scalar(depth_m));
  bundle.intrinsics = {32, 24, 30.0, 30.0, 15.5, 11.5};
  bundle.T_base_camera =
      core::make_pose(Eigen::Vector3d(-0.9, 0, 0.35), Eigen::Vector3d(0, 0, 1), 0.2);
  bundle.parts.push_back({"body", cv::Mat(24, 32, CV_8U, cv::Scalar(255))});
  return bundle;
}

TEST(ReplayCamera, ServesAFolderOfBundlesInOrderThenHoldsTheLast) {
  const fs::path folder = fresh_dir("sequence");
  for (int k = 0; k < 3; ++k)
    core::write_scene_bundle(folder / ("frame_" + std::to_string(k)),
                             small_bundle(0.5f + 0.1f * k));
  ReplayCamera camera(folder);
  ASSERT_EQ(camera.bundle_paths().size(), 3u);
  EXPECT_EQ(camera.intrinsics().width, 32);
  EXPECT_NEAR(camera.T_base_camera().translation().x(), -0.9, 1e-12);
  for (int k = 0; k < 5; ++k) {
    const RgbdFrame frame = camera.capture();
    const int expected = std::min(k, 2);
    // depth.png quantises to depth_scale (1 mm).
    EXPECT_NEAR(frame.depth_m.at<float>(5, 7), 0.5 + 0.1 * expected, 0.0011) << k;
  }
  EXPECT_EQ(camera.captures(), 5u);
}

TEST(ReplayCamera, CalibrationOverridesTheBundlesExtrinsics) {
  GV2R_SKIP_WITHOUT_SHARED_DATA();
  ReplayCameraOptions options;
  CameraCalibration calibration;
  calibration.T_base_camera =
      core::make_pose(Eigen::Vector3d(0.5, 0.0, 1.0), Eigen::Vector3d(1, 0, 0), 3.0);
  calibration.method = "test";
  options.calibration = calibration;
  ReplayCamera camera(kRealScene, options);
  EXPECT_LT((camera.T_base_camera().matrix() - calibration.T_base_camera.matrix()).norm(), 1e-12);
}

TEST(ReplayCamera, BadSourcesAreInputErrorsNamingThePath) {
  EXPECT_NE(error_of("/nonexistent/replay").find("/nonexistent/replay: not a directory"),
            std::string::npos);
  const fs::path empty = fresh_dir("empty");
  EXPECT_NE(error_of(empty).find("holds no scene bundle"), std::string::npos) << error_of(empty);
  const fs::path mixed = fresh_dir("mixed");
  core::write_scene_bundle(mixed / "a", small_bundle(0.5f));
  fs::create_directories(mixed / "b_not_a_bundle");
  EXPECT_NE(error_of(mixed).find("b_not_a_bundle"), std::string::npos) << error_of(mixed);
}

TEST(ReplayCamera, BundlesFromAnotherCameraAreRefused) {
  const fs::path folder = fresh_dir("two_cameras");
  core::SceneBundle bundle = small_bundle(0.5f);
  core::write_scene_bundle(folder / "0", bundle);
  bundle.intrinsics.fx += 10.0;
  core::write_scene_bundle(folder / "1", bundle);
  std::string error = error_of(folder);
  EXPECT_NE(error.find("intrinsics differ"), std::string::npos) << error;

  const fs::path moved = fresh_dir("moved_camera");
  bundle = small_bundle(0.5f);
  core::write_scene_bundle(moved / "0", bundle);
  bundle.T_base_camera.translation().x() += 0.05;
  core::write_scene_bundle(moved / "1", bundle);
  error = error_of(moved);
  EXPECT_NE(error.find("T_base_camera differs"), std::string::npos) << error;
  // With a calibration file the bundles' extrinsics are not used, so they may differ.
  ReplayCameraOptions options;
  options.calibration = CameraCalibration{core::Pose::Identity(), "test", "", "", {}, {}};
  ReplayCamera calibrated(moved, options);
  calibrated.capture();
  EXPECT_NO_THROW(calibrated.capture());
}

}  // namespace
}  // namespace gv2r::hw::replay
