#include "sim/render/renderer.hpp"

#include <gtest/gtest.h>

#include <cstdlib>

#include "sim/model/mujoco_state.hpp"
#include "sim/model/robot_mjcf.hpp"
#include "sim/tasks/sweeping_task.hpp"
#include "sim/twin/twin.hpp"
#include "tests/sim/twin_fixture.hpp"

namespace gv2r::sim {
namespace {

using testing::test_options;

// Base-frame point seen at pixel (u, v) with depth z, through the true camera pose.
Eigen::Vector3d back_project(const Twin& twin, int u, int v, float z) {
  return twin.T_base_camera_true() * twin.intrinsics().back_project(u, v, z);
}

TEST(Renderer, RendersWithoutADisplay) {
  ::unsetenv("DISPLAY");
  Twin twin(test_options("pouring", LayoutLevel::kFixed, 1, 160, 120));
  const RenderedFrame frame = twin.render();
  ASSERT_EQ(frame.rgb.type(), CV_8UC3);
  ASSERT_EQ(frame.rgb.cols, 160);
  ASSERT_EQ(frame.rgb.rows, 120);
  EXPECT_EQ(frame.depth_m.type(), CV_32F);
  EXPECT_EQ(frame.geom_ids.type(), CV_32S);
  cv::Scalar mean, stddev;
  cv::meanStdDev(frame.rgb, mean, stddev);
  EXPECT_GT(stddev[0], 10.0);  // an image with content, not a blank buffer
  // The same state renders the same pixels again with the same (reused) context.
  const RenderedFrame again = twin.render();
  EXPECT_EQ(cv::norm(frame.rgb, again.rgb, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(frame.depth_m, again.depth_m, cv::NORM_INF), 0.0);
}

TEST(Renderer, TableDepthMatchesTheRayPlaneIntersection) {
  // Exact pinhole check: for every table pixel, the analytic depth of the ray through the
  // pixel centre hitting z = 0 equals the rendered depth. A principal point off by half a
  // pixel would show errors of about 1.5 mm at this size.
  Twin twin(test_options("delivery", LayoutLevel::kFixed, 1, 320, 240));
  const RenderedFrame frame = twin.render();
  const int table = require_id(twin.model(), mjOBJ_GEOM, "table");
  const core::Pose T = twin.T_base_camera_true();
  const core::Intrinsics K = twin.intrinsics();
  double worst = 0.0;
  int pixels = 0;
  for (int v = 0; v < frame.depth_m.rows; ++v)
    for (int u = 0; u < frame.depth_m.cols; ++u) {
      if (frame.geom_ids.at<int>(v, u) != table) continue;
      const Eigen::Vector3d ray_base = T.linear() * K.back_project(u, v, 1.0);
      const double expected_z = -T.translation().z() / ray_base.z();
      worst = std::max(worst, std::fabs(frame.depth_m.at<float>(v, u) - expected_z));
      ++pixels;
    }
  EXPECT_GT(pixels, 320 * 240 / 3);
  EXPECT_LT(worst, 2e-4);
}

TEST(Renderer, BackProjectedDepthLiesOnKnownObjectsWithinOneMillimetre) {
  using G = SweepingGeometry;
  Twin twin(test_options("sweeping", LayoutLevel::kMild, 4, 320, 240));
  const RenderedFrame frame = twin.render();
  const int block = require_id(twin.model(), mjOBJ_GEOM, "block/block/0");
  const int table = require_id(twin.model(), mjOBJ_GEOM, "table");
  const core::Pose T_base_block = geom_pose(twin.data(), block);
  double worst_block = 0.0, worst_table = 0.0;
  int block_pixels = 0;
  for (int v = 0; v < frame.depth_m.rows; ++v)
    for (int u = 0; u < frame.depth_m.cols; ++u) {
      const int id = frame.geom_ids.at<int>(v, u);
      const Eigen::Vector3d p_base = back_project(twin, u, v, frame.depth_m.at<float>(v, u));
      if (id == block) {
        // Distance of the point to the cube's surface (the point is on or inside it).
        const Eigen::Vector3d p = T_base_block.inverse() * p_base;
        const double surface =
            (p.cwiseAbs() - Eigen::Vector3d::Constant(G::kBlockHalfSize)).maxCoeff();
        worst_block = std::max(worst_block, std::fabs(surface));
        ++block_pixels;
      } else if (id == table) {
        worst_table = std::max(worst_table, std::fabs(p_base.z()));
      }
    }
  EXPECT_GT(block_pixels, 50);
  EXPECT_LT(worst_block, 1e-3);
  EXPECT_LT(worst_table, 1e-3);
}

TEST(Renderer, OpenCvFrameProjectsObjectsWhereTheyAreDrawn) {
  // The optical frame is MuJoCo's camera frame turned 180 deg about x: a known point in
  // front of the camera projects onto the pixels of its geom.
  Twin twin(test_options("delivery", LayoutLevel::kFixed, 1, 320, 240));
  const RenderedFrame frame = twin.render();
  for (const std::string geom : {"tray/tray/0", "spatula/head/0", "spatula/handle/0"}) {
    const int id = require_id(twin.model(), mjOBJ_GEOM, geom);
    const core::Pose T_base_geom = geom_pose(twin.data(), id);
    // Top-face centre of the box.
    const double half_height = twin.model()->geom_size[3 * id + 2];
    const Eigen::Vector3d p_base = T_base_geom * Eigen::Vector3d(0, 0, half_height);
    const Eigen::Vector3d p_camera = twin.T_base_camera_true().inverse() * p_base;
    ASSERT_GT(p_camera.z(), 0.0) << geom;
    const Eigen::Vector2d uv = twin.intrinsics().project(p_camera);
    const int u = static_cast<int>(std::lround(uv.x())), v = static_cast<int>(std::lround(uv.y()));
    ASSERT_TRUE(twin.intrinsics().contains(u, v)) << geom;
    EXPECT_EQ(frame.geom_ids.at<int>(v, u), id) << geom;
    EXPECT_NEAR(frame.depth_m.at<float>(v, u), p_camera.z(), 1e-3) << geom;
  }
}

TEST(Renderer, HidesTheRobotOnRequest) {
  Twin twin(test_options("lifting"));
  auto robot_pixels = [&](const RenderedFrame& frame) {
    int count = 0;
    for (int v = 0; v < frame.geom_ids.rows; ++v)
      for (int u = 0; u < frame.geom_ids.cols; ++u) {
        const int id = frame.geom_ids.at<int>(v, u);
        if (id >= 0 && twin.model()->geom_group[id] == kRobotGeomGroup) ++count;
      }
    return count;
  };
  RenderOptions options;
  EXPECT_GT(robot_pixels(twin.render(options)), 100);
  options.show_robot = false;
  const RenderedFrame hidden = twin.render(options);
  EXPECT_EQ(robot_pixels(hidden), 0);
  // Still the same scene otherwise: the pot is drawn.
  EXPECT_GT(cv::countNonZero(twin.part_masks(hidden, "pot")[0].mask), 100);
}

TEST(Renderer, RejectsASizeLargerThanTheOffscreenBuffer) {
  Twin twin(test_options("lifting"));
  EXPECT_THROW(Renderer(twin.model(), "rgbd", 4096, 4096), std::runtime_error);
  EXPECT_THROW(Renderer(twin.model(), "no_such_camera", 64, 48), std::runtime_error);
}

}  // namespace
}  // namespace gv2r::sim
