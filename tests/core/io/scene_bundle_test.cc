#include "core/io/scene_bundle.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "core/common/error.hpp"
#include "core/io/json_file.hpp"
#include "core/io/text_file.hpp"
#include "tests/common/shared_data.hpp"

namespace gv2r::core {
namespace {
namespace fs = std::filesystem;

const fs::path kRealScene = fs::path(GV2R_SHARED_DATA_DIR) / "rigvid-wateringcan" / "scene";

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::path(GV2R_TEST_OUTPUT_DIR) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// Copies the real bundle so a test can break one file of it.
fs::path copy_real_scene(const std::string& name) {
  const fs::path dir = fresh_dir(name);
  fs::copy(kRealScene, dir, fs::copy_options::recursive);
  for (const auto& entry : fs::recursive_directory_iterator(dir))
    fs::permissions(entry.path(), fs::perms::owner_all, fs::perm_options::add);
  return dir;
}

std::string error_of(const fs::path& dir) {
  try {
    read_scene_bundle(dir);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(SceneBundle, ReadsTheRealWateringCanObservation) {
  GV2R_SKIP_WITHOUT_SHARED_DATA();
  const SceneBundle bundle = read_scene_bundle(kRealScene);
  EXPECT_EQ(bundle.rgb.cols, 1280);
  EXPECT_EQ(bundle.rgb.rows, 720);
  EXPECT_EQ(bundle.depth_m.type(), CV_32F);
  ASSERT_EQ(bundle.parts.size(), 1u);
  EXPECT_EQ(bundle.parts[0].name, "can");
  EXPECT_EQ(bundle.task, "pouring");
  EXPECT_NEAR(bundle.intrinsics.fx, 748.421326, 1e-9);
  // Real depth has holes: some pixels are invalid, most are not.
  const int valid = cv::countNonZero(bundle.depth_m > 0.0f);
  EXPECT_GT(valid, bundle.rgb.total() / 2);
  EXPECT_LT(valid, static_cast<int>(bundle.rgb.total()));
  EXPECT_NEAR(bundle.T_base_camera.translation().x(), -0.9, 1e-12);
}

TEST(SceneBundle, RoundTripsThroughWrite) {
  GV2R_SKIP_WITHOUT_SHARED_DATA();
  const SceneBundle bundle = read_scene_bundle(kRealScene);
  const fs::path dir = fresh_dir("roundtrip");
  write_scene_bundle(dir, bundle);
  const SceneBundle again = read_scene_bundle(dir);
  EXPECT_EQ(cv::norm(bundle.rgb, again.rgb, cv::NORM_INF), 0.0);
  EXPECT_LT(cv::norm(bundle.depth_m, again.depth_m, cv::NORM_INF), 1e-6);
  EXPECT_EQ(cv::norm(bundle.parts[0].mask, again.parts[0].mask, cv::NORM_INF), 0.0);
  EXPECT_TRUE(bundle.T_base_camera.isApprox(again.T_base_camera, 1e-12));
}

TEST(SceneBundle, MissingFilesAreNamed) {
  GV2R_SKIP_WITHOUT_SHARED_DATA();
  const fs::path dir = copy_real_scene("missing");
  fs::remove(dir / "rgb.png");
  fs::remove(dir / "camera.json");
  const std::string message = error_of(dir);
  EXPECT_NE(message.find("rgb.png: missing"), std::string::npos) << message;
  EXPECT_NE(message.find("camera.json: missing"), std::string::npos) << message;
}

TEST(SceneBundle, EightBitDepthIsRejected) {
  GV2R_SKIP_WITHOUT_SHARED_DATA();
  const fs::path dir = copy_real_scene("depth8");
  cv::imwrite((dir / "depth.png").string(), cv::Mat(720, 1280, CV_8U, cv::Scalar(100)));
  EXPECT_NE(error_of(dir).find("depth.png: depth must be 16-bit"), std::string::npos);
}

// libpng gives up part-way through the pixels after OpenCV allocated the 16-bit image: the
// bundle names the file instead of failing on the empty image it got back.
TEST(SceneBundle, DepthThatFailsPartWayThroughDecodingIsNamed) {
  GV2R_SKIP_WITHOUT_SHARED_DATA();
  const fs::path dir = copy_real_scene("depthcut");
  std::string bytes = read_file_text(dir / "depth.png").value_or(std::string());
  bytes.erase(bytes.size() / 2, 4);
  std::ofstream(dir / "depth.png", std::ios::binary | std::ios::trunc)
      .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  EXPECT_NE(error_of(dir).find("depth.png: missing or unreadable image"), std::string::npos);
}

TEST(SceneBundle, DepthOfAnotherSizeIsRejected) {
  GV2R_SKIP_WITHOUT_SHARED_DATA();
  const fs::path dir = copy_real_scene("depthsize");
  cv::imwrite((dir / "depth.png").string(), cv::Mat(480, 640, CV_16U, cv::Scalar(800)));
  EXPECT_NE(error_of(dir).find("differs from rgb.png"), std::string::npos);
}

TEST(SceneBundle, BadMasksAreRejected) {
  GV2R_SKIP_WITHOUT_SHARED_DATA();
  {
    const fs::path dir = copy_real_scene("masksize");
    cv::imwrite((dir / "masks" / "can.png").string(), cv::Mat(10, 10, CV_8U, cv::Scalar(255)));
    EXPECT_NE(error_of(dir).find("can.png: size differs"), std::string::npos);
  }
  {
    const fs::path dir = copy_real_scene("maskempty");
    cv::imwrite((dir / "masks" / "can.png").string(), cv::Mat::zeros(720, 1280, CV_8U));
    EXPECT_NE(error_of(dir).find("can.png: mask is empty"), std::string::npos);
  }
  {
    const fs::path dir = copy_real_scene("masknodepth");
    cv::Mat depth = cv::imread((dir / "depth.png").string(), cv::IMREAD_UNCHANGED);
    const cv::Mat mask = cv::imread((dir / "masks" / "can.png").string(), cv::IMREAD_GRAYSCALE);
    depth.setTo(0, mask);
    cv::imwrite((dir / "depth.png").string(), depth);
    EXPECT_NE(error_of(dir).find("no valid depth inside the mask"), std::string::npos);
  }
}

TEST(SceneBundle, ATaskPartWithoutAMaskFileIsNamed) {
  GV2R_SKIP_WITHOUT_SHARED_DATA();
  const fs::path dir = copy_real_scene("taskpartnomask");
  auto task = read_json_file(dir / "task.json");
  task["parts"] = {"can", "spout"};
  write_json_file(dir / "task.json", task);
  EXPECT_EQ(error_of(dir),
            (dir / "task.json").string() + ": part 'spout' has no mask file (masks/spout.png)");
}

TEST(SceneBundle, AMaskTooSmallToSampleAnchorsIsNamed) {
  GV2R_SKIP_WITHOUT_SHARED_DATA();
  const fs::path dir = copy_real_scene("masktiny");
  const cv::Mat can = cv::imread((dir / "masks" / "can.png").string(), cv::IMREAD_GRAYSCALE);
  std::vector<cv::Point> inside;
  cv::findNonZero(can, inside);
  ASSERT_GT(inside.size(), 20u);
  const cv::Point middle = inside[inside.size() / 2];
  const int x0 = std::min(middle.x, can.cols - 20);  // a row of up to 20 pixels fits
  for (const int pixels : {1, 19}) {
    cv::Mat tiny = cv::Mat::zeros(can.size(), CV_8U);
    for (int i = 0; i < pixels; ++i) tiny.at<uchar>(middle.y, x0 + i) = 255;
    cv::imwrite((dir / "masks" / "can.png").string(), tiny);
    EXPECT_EQ(error_of(dir), (dir / "masks" / "can.png").string() +
                                 ": mask too small to sample anchors: " + std::to_string(pixels) +
                                 " of at least 20 pixels");
  }
  cv::imwrite((dir / "masks" / "can.png").string(), can);
  EXPECT_EQ(error_of(dir), "");
}

TEST(SceneBundle, BadIntrinsicsAndNonRigidExtrinsicsAreRejected) {
  GV2R_SKIP_WITHOUT_SHARED_DATA();
  const fs::path dir = copy_real_scene("badcamera");
  auto camera = read_json_file(dir / "camera.json");
  camera["fx"] = -5.0;
  camera["T_base_camera"] = {2, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  write_json_file(dir / "camera.json", camera);
  const std::string message = error_of(dir);
  EXPECT_NE(message.find("'fx' must be finite and positive"), std::string::npos) << message;
  EXPECT_NE(message.find("T_base_camera: rotation part is not a rotation"), std::string::npos)
      << message;
}

// Rewrites one field of camera.json as raw text (values a JSON library would not write).
void set_raw_field(const fs::path& dir, const std::string& key, const std::string& raw) {
  std::string text = read_json_file(dir / "camera.json").dump();
  const std::string quoted = "\"" + key + "\":";
  const size_t start = text.find(quoted) + quoted.size();
  const size_t end = text.find_first_of(",}", start);
  text.replace(start, end - start, raw);
  std::ofstream(dir / "camera.json") << text;
}

TEST(SceneBundle, NumbersBeyondDoubleAreInputErrorsNamingTheFile) {
  GV2R_SKIP_WITHOUT_SHARED_DATA();
  const fs::path dir = copy_real_scene("overflowcamera");
  set_raw_field(dir, "fx", "1e999");
  const std::string message = error_of(dir);
  EXPECT_NE(message.find((dir / "camera.json").string() + ": not valid JSON"), std::string::npos)
      << message;
  EXPECT_NE(message.find("number overflow parsing '1e999'"), std::string::npos) << message;
}

TEST(SceneBundle, PrincipalPointOutsideTheImageAndAbsurdSizesAreRejected) {
  GV2R_SKIP_WITHOUT_SHARED_DATA();
  const fs::path dir = copy_real_scene("outsidecamera");
  set_raw_field(dir, "cx", "5000");
  std::string message = error_of(dir);
  EXPECT_NE(message.find("'cx' = 5000 is outside the image"), std::string::npos) << message;
  set_raw_field(dir, "cx", "100");
  set_raw_field(dir, "cy", "-1");
  EXPECT_NE(error_of(dir).find("'cy' = -1 is outside the image"), std::string::npos);
  set_raw_field(dir, "cy", "100");
  set_raw_field(dir, "width", "2147483648");
  message = error_of(dir);
  EXPECT_NE(message.find("'width' must be an integer in 1..65535"), std::string::npos) << message;
  set_raw_field(dir, "width", "640.5");
  EXPECT_NE(error_of(dir).find("'width' must be an integer"), std::string::npos);
}

TEST(SceneBundle, SaturatedDepthIsOutOfTheSensorsRange) {
  GV2R_SKIP_WITHOUT_SHARED_DATA();
  const fs::path dir = copy_real_scene("saturateddepth");
  const cv::Mat depth = cv::imread((dir / "depth.png").string(), cv::IMREAD_UNCHANGED);
  cv::imwrite((dir / "depth.png").string(), cv::Mat(depth.size(), CV_16UC1, cv::Scalar(65535)));
  const std::string message = error_of(dir);
  EXPECT_NE(message.find("depth.png inside the mask is beyond 20 m"), std::string::npos) << message;
}

TEST(SceneBundle, CameraJsonThatIsADirectoryIsNamed) {
  GV2R_SKIP_WITHOUT_SHARED_DATA();
  const fs::path dir = copy_real_scene("directorycamera");
  fs::remove(dir / "camera.json");
  fs::create_directories(dir / "camera.json");
  const std::string message = error_of(dir);
  EXPECT_NE(message.find("camera.json: is a directory"), std::string::npos) << message;
}

}  // namespace
}  // namespace gv2r::core
