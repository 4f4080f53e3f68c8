#include "hardware/camera_calibration.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/common/error.hpp"

namespace gv2r::hw {
namespace {
namespace fs = std::filesystem;

fs::path write_file(const std::string& name, const std::string& text) {
  const fs::path dir = fs::path(GV2R_TEST_OUTPUT_DIR) / "calibration";
  fs::create_directories(dir);
  const fs::path path = dir / name;
  std::ofstream(path) << text;
  return path;
}

std::string error_of(const fs::path& path) {
  try {
    read_camera_calibration(path);
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}

const char* kRigid = "[0,0,1,-0.9, -1,0,0,0, 0,-1,0,0.35, 0,0,0,1]";

TEST(CameraCalibration, ReadsAValidFile) {
  const fs::path path = write_file(
      "valid.json", std::string("{\"T_base_camera\":") + kRigid +
                        ",\"method\":\"eye-to-hand, 20 poses, OpenCV calibrateRobotWorldHandEye\","
                        "\"camera_serial\":\"123622270136\",\"date\":\"2025-03-14\","
                        "\"residual_translation_mm\":1.9,\"residual_rotation_deg\":0.4,"
                        "\"notes\":{\"board\":\"ChArUco 7x5\"}}");
  const CameraCalibration calibration = read_camera_calibration(path);
  EXPECT_NEAR(calibration.T_base_camera.translation().x(), -0.9, 1e-12);
  EXPECT_NEAR(calibration.T_base_camera.linear()(0, 2), 1.0, 1e-12);
  EXPECT_EQ(calibration.camera_serial, "123622270136");
  EXPECT_EQ(calibration.date, "2025-03-14");
  EXPECT_DOUBLE_EQ(*calibration.residual_translation_mm, 1.9);
  EXPECT_DOUBLE_EQ(*calibration.residual_rotation_deg, 0.4);
}

TEST(CameraCalibration, WriteThenReadRoundTrips) {
  CameraCalibration calibration;
  calibration.T_base_camera =
      core::make_pose(Eigen::Vector3d(0.1, -0.2, 0.5), Eigen::Vector3d(0, 0, 1), 0.7);
  calibration.method = "manual measurement";
  calibration.residual_translation_mm = 5.0;
  const fs::path path = fs::path(GV2R_TEST_OUTPUT_DIR) / "calibration" / "roundtrip.json";
  write_camera_calibration(path, calibration);
  const CameraCalibration back = read_camera_calibration(path);
  EXPECT_LT((back.T_base_camera.matrix() - calibration.T_base_camera.matrix()).norm(), 1e-12);
  EXPECT_EQ(back.method, "manual measurement");
  EXPECT_FALSE(back.residual_rotation_deg.has_value());
}

TEST(CameraCalibration, EveryProblemIsReportedAtOnceNamingFileAndFields) {
  const fs::path path = write_file(
      "bad.json", "{\"T_base_camera\":[1,2,3],\"methd\":\"typo\",\"residual_rotation_deg\":-1}");
  const std::string error = error_of(path);
  EXPECT_NE(error.find(path.string()), std::string::npos) << error;
  EXPECT_NE(error.find("unknown field 'methd'"), std::string::npos) << error;
  EXPECT_NE(error.find("'T_base_camera' must be an array of 16 numbers"), std::string::npos)
      << error;
  EXPECT_NE(error.find("missing field 'method'"), std::string::npos) << error;
  EXPECT_NE(error.find("'residual_rotation_deg' must be a number >= 0"), std::string::npos)
      << error;
}

TEST(CameraCalibration, NonRigidTransformIsRefused) {
  const fs::path path = write_file(
      "scaled.json", "{\"T_base_camera\":[2,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1],\"method\":\"x\"}");
  EXPECT_NE(error_of(path).find("not a rotation"), std::string::npos) << error_of(path);
  const fs::path missing = write_file("missing.json", "{\"method\":\"x\"}");
  EXPECT_NE(error_of(missing).find("missing field 'T_base_camera'"), std::string::npos);
  EXPECT_NE(error_of(write_file("notjson.json", "{oops")).find("not valid JSON"),
            std::string::npos);
  // A number beyond double is an input error naming the file, not an internal error.
  const fs::path overflow =
      write_file("overflow.json",
                 "{\"T_base_camera\":[1e999,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1],\"method\":\"x\"}");
  EXPECT_NE(error_of(overflow).find(overflow.string() + ": not valid JSON"), std::string::npos)
      << error_of(overflow);
  EXPECT_NE(error_of("/nonexistent/calibration.json").find("missing or unreadable"),
            std::string::npos);
  const fs::path empty_method = write_file(
      "empty_method.json", std::string("{\"T_base_camera\":") + kRigid + ",\"method\":\"\"}");
  EXPECT_NE(error_of(empty_method).find("'method' must be a non-empty string"), std::string::npos);
}

}  // namespace
}  // namespace gv2r::hw
