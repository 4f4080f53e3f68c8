#include "core/verify/support_check.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "tests/fixtures/synthetic_rgbd.hpp"

namespace gv2r::core {
namespace {

// A box standing on the table (base z = 0), seen obliquely from above as in the twin.
struct BoxOnTable {
  fixtures::Box box;
  Pose T_base_camera = fixtures::default_camera();
  SceneBundle scene = fixtures::render_on_table(box, T_base_camera, fixtures::vga_intrinsics());
  SupportCheck check = *SupportCheck::from_scene(scene, scene.object_mask());

  // A candidate whose frame t moves the object by motions[t] (base frame, about the box's
  // footprint centre); frames listed in `invalid` are invalid.
  CandidateResult candidate(const std::vector<Pose>& motions, std::vector<int> invalid = {}) {
    CandidateResult result;
    result.accepted = true;
    const Pose about = Pose(Eigen::Translation3d(box.centre_xy.x(), box.centre_xy.y(), 0.0));
    for (size_t t = 0; t < motions.size(); ++t) {
      FrameEstimate frame;
      frame.valid = std::find(invalid.begin(), invalid.end(), static_cast<int>(t)) == invalid.end();
      const Pose dT_base = about * motions[t] * about.inverse();
      frame.dT_camera = T_base_camera.inverse() * dT_base * T_base_camera;
      result.frames.push_back(frame);
    }
    return result;
  }
};

Pose translation(double x, double y, double z) { return Pose(Eigen::Translation3d(x, y, z)); }

Pose tilt_about_x(double degrees) {
  return Pose(Eigen::AngleAxisd(degrees * std::numbers::pi / 180.0, Eigen::Vector3d::UnitX()));
}

TEST(SupportCheck, FindsTheTableUnderTheObjectFromDepthAlone) {
  BoxOnTable s;
  // The fitted plane is the table z = 0 seen from the camera: its normal is base +z.
  const Eigen::Vector3d normal_base = s.T_base_camera.linear() * s.check.support().normal;
  EXPECT_GT(normal_base.z(), 0.999);
  const Eigen::Vector3d on_table(0.3, 0.1, 0.0);
  EXPECT_NEAR(s.check.support().signed_distance(s.T_base_camera.inverse() * on_table), 0.0, 0.002);
  EXPECT_GT(s.check.object_points().size(), 100u);
}

TEST(SupportCheck, LiftsSlidesAndTiltsAboveTheTableArePlausible) {
  BoxOnTable s;
  const std::vector<Pose> lift_and_tilt = {Pose::Identity(), translation(0, 0, 0.05),
                                           translation(0, 0, 0.10) * tilt_about_x(40)};
  EXPECT_FALSE(s.check.violation(s.candidate(lift_and_tilt), 0.02).has_value());
  const std::vector<Pose> slide = {Pose::Identity(), translation(0.05, 0, 0),
                                   translation(0.10, 0.03, 0)};
  EXPECT_FALSE(s.check.violation(s.candidate(slide), 0.02).has_value());
  // Tipping over an edge of the footprint keeps every point above the table.
  const Pose edge = translation(0, 0.025, 0);
  const std::vector<Pose> tip = {Pose::Identity(), edge * tilt_about_x(-60) * edge.inverse()};
  EXPECT_FALSE(s.check.violation(s.candidate(tip), 0.02).has_value());
}

TEST(SupportCheck, AMotionIntoTheTableIsRefusedAtItsFirstFrame) {
  BoxOnTable s;
  const std::vector<Pose> sink = {Pose::Identity(), translation(0, 0, -0.01),
                                  translation(0, 0, -0.03), translation(0, 0, -0.06)};
  const auto reason = s.check.violation(s.candidate(sink), 0.02);
  ASSERT_TRUE(reason.has_value());
  EXPECT_NE(
      reason->find("implausible motion: frame 2 moves the object 30 mm into its support plane"),
      std::string::npos)
      << *reason;
  EXPECT_FALSE(s.check.violation(s.candidate(sink), 0.07).has_value()) << "within the bound";
  // Invalid frames carry no motion of the object and are not judged.
  EXPECT_FALSE(s.check.violation(s.candidate(sink, {2, 3}), 0.02).has_value());
}

// A shrinking object reads as moving away along the camera's rays: for a camera looking down
// at the table, that is down into it.
TEST(SupportCheck, TheApproachThatAShrinkingVideoReadsAsIsRefused) {
  BoxOnTable s;
  const Eigen::Vector3d centre = s.T_base_camera.inverse() * Eigen::Vector3d(0.4, 0.0, 0.04);
  std::vector<Pose> away_base;
  for (const double scale : {1.0, 0.98, 0.9}) {
    // Scaling the image by s about the object moves it to depth z / s along its ray.
    const Eigen::Vector3d moved = centre / scale;
    const Eigen::Vector3d shift_base = s.T_base_camera.linear() * (moved - centre);
    away_base.push_back(translation(shift_base.x(), shift_base.y(), shift_base.z()));
  }
  const auto reason = s.check.violation(s.candidate(away_base), 0.02);
  ASSERT_TRUE(reason.has_value());
  EXPECT_NE(reason->find("frame 2"), std::string::npos) << *reason;
}

TEST(SupportCheck, NoTableInViewMeansNoCheck) {
  BoxOnTable s;
  SceneBundle floating = s.scene;
  const cv::Mat mask = floating.object_mask();
  floating.depth_m.setTo(0.0f, mask == 0);  // only the object has depth
  EXPECT_FALSE(SupportCheck::from_scene(floating, mask).has_value());
}

}  // namespace
}  // namespace gv2r::core
