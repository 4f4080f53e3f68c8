#include "core/synthetic/rgbd_rerender.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <optional>

#include "core/geometry/support_plane.hpp"
#include "core/io/json_file.hpp"
#include "core/synthetic/rerender_case.hpp"
#include "core/synthetic/rerender_motions.hpp"
#include "core/synthetic/wateringcan_scene_objects.hpp"

namespace gv2r::core {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

std::filesystem::path shared_scene_dir() {
  return std::filesystem::path(GV2R_SHARED_DATA_DIR) / "rigvid-wateringcan" / "scene";
}

// The shared real frame at half its size (640x360), to keep each test fast.
std::optional<SceneBundle> half_size_scene() {
  if (!std::filesystem::exists(shared_scene_dir() / "rgb.png")) return std::nullopt;
  const SceneBundle full = read_scene_bundle(shared_scene_dir());
  SceneBundle half = full;
  const cv::Size size(full.rgb.cols / 2, full.rgb.rows / 2);
  half.intrinsics = full.intrinsics.scaled_to(size.width, size.height);
  cv::resize(full.rgb, half.rgb, size, 0, 0, cv::INTER_AREA);
  cv::resize(full.depth_m, half.depth_m, size, 0, 0, cv::INTER_NEAREST);
  for (auto& part : half.parts) cv::resize(part.mask, part.mask, size, 0, 0, cv::INTER_NEAREST);
  return half;
}

// Parabola fit through the score's minimum and its neighbours, per axis.
Eigen::Vector2d subpixel_minimum(const cv::Mat& score, const cv::Point& at) {
  const auto offset = [](float minus, float centre, float plus) {
    const float curvature = minus - 2 * centre + plus;
    return curvature > 0 ? 0.5 * (minus - plus) / curvature : 0.0;
  };
  Eigen::Vector2d d = Eigen::Vector2d::Zero();
  if (at.x > 0 && at.x + 1 < score.cols)
    d.x() = offset(score.at<float>(at.y, at.x - 1), score.at<float>(at),
                   score.at<float>(at.y, at.x + 1));
  if (at.y > 0 && at.y + 1 < score.rows)
    d.y() = offset(score.at<float>(at.y - 1, at.x), score.at<float>(at),
                   score.at<float>(at.y + 1, at.x));
  return d;
}

#define REQUIRE_SHARED_SCENE(scene)                                                          \
  const std::optional<SceneBundle> scene = half_size_scene();                                \
  if (!scene)                                                                                \
  GTEST_SKIP() << "the real frame rigvid-wateringcan/scene is not in GV2R_SHARED_DATA_DIR (" \
               << GV2R_SHARED_DATA_DIR << ")"

TEST(RgbdRerender, IdentityReproducesTheObservationInsideTheMask) {
  REQUIRE_SHARED_SCENE(scene);
  for (const std::string name : {"can", "plant"}) {
    const RgbdRerenderer object(*scene, wateringcan_scene_object_mask(*scene, name));
    const RerenderedFrame frame = object.render(Pose::Identity(), scene->intrinsics);
    cv::Mat diff;
    cv::absdiff(frame.rgb, scene->rgb, diff);
    const double mean = cv::mean(diff, object.object_mask())[0];
    EXPECT_LT(mean, 1.0) << name;
    // What the renderer keeps is drawn, but for pixels on no surface quad (a depth step on
    // every side, or a corner touching the rest diagonally only).
    EXPECT_LT(cv::countNonZero(object.object_mask() & ~frame.coverage),
              cv::countNonZero(object.object_mask()) / 200)
        << name;
  }
}

// Rotation by `angle` about the axis from the centroid c to the camera, then `translation`.
Pose turn_in_view(const Eigen::Vector3d& c, double angle, const Eigen::Vector3d& translation) {
  Pose T = Pose::Identity();
  T.linear() = Eigen::AngleAxisd(angle, (-c).normalized()).toRotationMatrix();
  T.translation() = c - T.linear() * c + translation;
  return T;
}

// How many of the object's `count` strongest corners are found in the frame rendered under dT
// (template matching of their real 15x15 patch, sub-pixel) within 1 px of K.project(dT * p).
int corners_found_where_projected(const SceneBundle& scene, const std::string& name, const Pose& dT,
                                  int count) {
  const RgbdRerenderer object(scene, wateringcan_scene_object_mask(scene, name));
  const RerenderedFrame frame = object.render(dT, scene.intrinsics);
  cv::Mat gray, inner;
  cv::cvtColor(scene.rgb, gray, cv::COLOR_BGR2GRAY);
  cv::erode(object.object_mask(), inner, cv::Mat(), {-1, -1}, 8);
  std::vector<cv::Point2f> corners;
  cv::goodFeaturesToTrack(gray, corners, count, 0.05, 15, inner);
  int within = 0;
  const int half = 7, search = 12;
  for (const auto& corner : corners) {
    const cv::Point q(cvRound(corner.x), cvRound(corner.y));
    const Eigen::Vector2d expected = scene.intrinsics.project(
        dT * scene.intrinsics.back_project(q.x, q.y, object.object_depth_m().at<float>(q)));
    const cv::Mat patch = scene.rgb(cv::Rect(q.x - half, q.y - half, 2 * half + 1, 2 * half + 1));
    const cv::Rect window(cvRound(expected.x()) - half - search,
                          cvRound(expected.y()) - half - search, 2 * (half + search) + 1,
                          2 * (half + search) + 1);
    if ((window & cv::Rect(0, 0, frame.rgb.cols, frame.rgb.rows)) != window) continue;
    cv::Mat score;
    cv::matchTemplate(frame.rgb(window), patch, score, cv::TM_SQDIFF);
    cv::Point best;
    cv::minMaxLoc(score, nullptr, nullptr, &best);
    const Eigen::Vector2d found =
        Eigen::Vector2d(window.x + half + best.x, window.y + half + best.y) +
        subpixel_minimum(score, best);
    within += (found - expected).norm() <= 1.0;
  }
  return within;
}

// Distinctive textured points land within a pixel of where the pose projects them under a
// translation: on the planar tablecloth patch and on the plant (whose leaves lie at different
// depths, so that the translation stays small against parallax inside a 15 px patch).
TEST(RgbdRerender, TexturedPointsLandWhereTheTranslationProjectsThem) {
  REQUIRE_SHARED_SCENE(scene);
  EXPECT_GE(
      corners_found_where_projected(
          *scene, "cloth_patch", make_pose({0.03, -0.04, 0.01}, Eigen::Quaterniond::Identity()), 8),
      7);
  EXPECT_GE(
      corners_found_where_projected(
          *scene, "plant", make_pose({0.012, -0.008, 0.0}, Eigen::Quaterniond::Identity()), 8),
      6);
}

// A rotation about the camera centre moves every point by the homography K R K^-1, whatever its
// depth: the rendered object is the observation warped by it.
TEST(RgbdRerender, RotationAboutTheCameraIsTheHomographyOfTheObservation) {
  REQUIRE_SHARED_SCENE(scene);
  const RgbdRerenderer plant(*scene, wateringcan_scene_object_mask(*scene, "plant"));
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(8 * kDeg, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(20 * kDeg, Eigen::Vector3d::UnitZ()))
                                .toRotationMatrix();
  Pose dT = Pose::Identity();
  dT.linear() = R;
  const RerenderedFrame frame = plant.render(dT, scene->intrinsics);
  const Eigen::Matrix3d H = scene->intrinsics.K() * R * scene->intrinsics.K().inverse();
  cv::Matx33d H_cv;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) H_cv(i, j) = H(i, j);
  cv::Mat expected, inner, diff;
  cv::warpPerspective(scene->rgb, expected, H_cv, scene->rgb.size());
  cv::erode(frame.coverage, inner, cv::Mat(), {-1, -1}, 2);
  cv::absdiff(frame.rgb, expected, diff);
  ASSERT_GT(cv::countNonZero(inner), 5000);
  EXPECT_LT(cv::mean(diff, inner)[0], 3.0);
}

// Magnified 2x and turned 65 degrees in the image, the object's silhouette is closed: every
// pixel inside it is drawn (a point splat of one pixel per source pixel would leave 3 of 4
// pixels empty).
TEST(RgbdRerender, NoHolesAtTwiceTheScaleAndAQuarterTurn) {
  REQUIRE_SHARED_SCENE(scene);
  for (const std::string name : {"can", "cloth_patch"}) {
    const RgbdRerenderer object(*scene, wateringcan_scene_object_mask(*scene, name));
    const Intrinsics K2 =
        scene->intrinsics.scaled_to(2 * scene->intrinsics.width, 2 * scene->intrinsics.height);
    const Pose turn = turn_in_view(object.centroid(), 65 * kDeg, Eigen::Vector3d::Zero());
    const RerenderedFrame frame = object.render(turn, K2);
    cv::Mat silhouette = cv::Mat::zeros(frame.coverage.size(), CV_8U);
    for (const auto& p : object.points()) {
      const Eigen::Vector2d uv = K2.project(turn * p);
      const cv::Point q(cvRound(uv.x()), cvRound(uv.y()));
      if (cv::Rect(0, 0, silhouette.cols, silhouette.rows).contains(q))
        silhouette.at<uchar>(q) = 255;
    }
    const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_ELLIPSE, {7, 7});
    cv::morphologyEx(silhouette, silhouette, cv::MORPH_CLOSE, kernel);
    cv::erode(silhouette, silhouette, cv::Mat(), {-1, -1}, 2);
    const int inside = cv::countNonZero(silhouette);
    const int holes = cv::countNonZero(silhouette & ~frame.coverage);
    ASSERT_GT(inside, 10000) << name;
    EXPECT_LT(holes, inside / 500) << name << ": " << holes << " of " << inside;
  }
}

TEST(RgbdRerender, BendMovesThePointsBeyondTheHingeOnly) {
  REQUIRE_SHARED_SCENE(scene);
  const RgbdRerenderer can(*scene, wateringcan_scene_object_mask(*scene, "can"));
  const MotionFrame frame = make_motion_frame(can.centroid(), scene->intrinsics,
                                              fit_support_plane(*scene, can.object_mask()));
  const Pose base = rigid_motion("lift", frame, 5).back();
  const PointWarp bend = nonrigid_warp("bend", frame, base, 1.0);
  int beyond = 0, moved_beyond = 0, before = 0, moved_before = 0;
  for (const auto& p : can.points()) {
    const double side = (p - frame.centroid).dot(frame.right);
    const double moved = (bend(p) - base * p).norm();
    if (side > 0.03) {
      ++beyond;
      moved_beyond += moved > 0.01;
    } else if (side < 0) {
      ++before;
      moved_before += moved > 1e-9;
    }
  }
  ASSERT_GT(beyond, 1000);
  EXPECT_EQ(moved_beyond, beyond);
  EXPECT_EQ(moved_before, 0);
  // The rendered image differs from the rigid one where the bent part is.
  const RerenderedFrame rigid = can.render(base, scene->intrinsics);
  const RerenderedFrame bent = can.render(bend, scene->intrinsics);
  EXPECT_GT(cv::countNonZero(rigid.coverage ^ bent.coverage), 2000);
}

TEST(RgbdRerender, SupportPlaneIsTheTable) {
  REQUIRE_SHARED_SCENE(scene);
  const auto table = fit_support_plane(*scene, scene->object_mask());
  ASSERT_TRUE(table.has_value());
  EXPECT_LT(table->normal.y(), -0.5);  // up in the image
  // The can stands on it: its lowest points are within 2 cm of the plane.
  const RgbdRerenderer can(*scene, wateringcan_scene_object_mask(*scene, "can"));
  double lowest = 1e9;
  for (const auto& p : can.points()) lowest = std::min(lowest, table->signed_distance(p));
  EXPECT_LT(std::abs(lowest), 0.02);
}

TEST(RerenderCase, CandidateCamerasAtScaleAndAspect) {
  const Intrinsics K{640, 360, 374.2, 374.0, 317.0, 174.0};
  const Intrinsics twice = candidate_intrinsics(K, 2, 0, 0, AspectFraming::extend);
  EXPECT_EQ(twice.width, 1280);
  EXPECT_EQ(twice.height, 720);
  const Intrinsics extend = candidate_intrinsics(K, 1, 4, 3, AspectFraming::extend);
  EXPECT_EQ(extend.width, 640);
  EXPECT_EQ(extend.height, 480);
  EXPECT_DOUBLE_EQ(extend.cy, K.cy + 60);
  const Intrinsics crop = candidate_intrinsics(K, 1, 4, 3, AspectFraming::crop);
  EXPECT_EQ(crop.width, 480);
  EXPECT_EQ(crop.height, 360);
  EXPECT_DOUBLE_EQ(crop.cx, K.cx - 80);
  EXPECT_DOUBLE_EQ(crop.fx, K.fx);
}

TEST(RerenderCase, WritesSceneVideosAndTruth) {
  if (!std::filesystem::exists(shared_scene_dir() / "rgb.png"))
    GTEST_SKIP() << "the real frame rigvid-wateringcan/scene is not in GV2R_SHARED_DATA_DIR ("
                 << GV2R_SHARED_DATA_DIR << ")";
  const std::filesystem::path out = std::filesystem::path(GV2R_TEST_OUTPUT_DIR) / "rerender_case";
  RerenderCaseOptions options;
  options.scene_dir = shared_scene_dir();
  options.object = "cloth_patch";
  options.observation_width = 320;
  options.observation_height = 180;
  options.candidate_scale = 2;
  options.frames = 4;
  options.kinds = {"lift", "bend"};
  const RerenderCase result = write_rerender_case(out, options);

  const SceneBundle scene = read_scene_bundle(result.scene_dir);
  EXPECT_EQ(scene.rgb.cols, 320);
  ASSERT_EQ(scene.parts.size(), 1u);
  EXPECT_EQ(scene.parts[0].name, "cloth_patch");
  const SceneBundle full = read_scene_bundle(shared_scene_dir());
  const Eigen::Vector3d centroid =
      RgbdRerenderer(full, wateringcan_scene_object_mask(full, "cloth_patch")).centroid();
  const nlohmann::json gt = read_json_file(out / "gt.json");
  ASSERT_EQ(gt["candidates"].size(), 2u);
  for (const auto& candidate : gt["candidates"]) {
    const std::string name = candidate["name"];
    EXPECT_EQ(candidate["rigid"].get<bool>(), name == "lift");
    ASSERT_EQ(candidate["frames"].size(), 4u);
    const Pose first = pose_from_row_major(candidate["frames"][0]["dT_camera"], "frame 0");
    const Pose last = pose_from_row_major(candidate["frames"][3]["dT_camera"], "frame 3");
    EXPECT_LT(rotation_distance(first, Pose::Identity()), 1e-9);
    EXPECT_NEAR(rotation_angle(last.linear()), 6 * kDeg, 1e-6);  // lift: 6 deg, 9 cm up
    EXPECT_NEAR((last * centroid - centroid).norm(), 0.09, 1e-6);
    cv::VideoCapture video((result.candidates_dir / (name + ".mp4")).string());
    ASSERT_TRUE(video.isOpened()) << name;
    EXPECT_EQ(video.get(cv::CAP_PROP_FRAME_WIDTH), 640);
    EXPECT_EQ(video.get(cv::CAP_PROP_FRAME_HEIGHT), 360);
    EXPECT_EQ(video.get(cv::CAP_PROP_FRAME_COUNT), 4);
  }
}

}  // namespace
}  // namespace gv2r::core
