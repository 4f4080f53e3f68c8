// The twin's observation written as a scene bundle reads back unchanged through the core's
// reader (the format `verify` and `plan` read).

#include <gtest/gtest.h>

#include "core/io/scene_bundle.hpp"
#include "sim/twin/twin.hpp"
#include "tests/sim/twin_fixture.hpp"

namespace gv2r::sim {
namespace {

using testing::test_options;

TEST(Snapshot, SceneBundleRoundTripsThroughTheCoreReader) {
  for (const std::string task : {"pouring", "lifting", "delivery", "sweeping"}) {
    Twin twin(test_options(task, LayoutLevel::kMild, 3, 320, 240));
    const core::SceneBundle written = twin.observation();
    const auto dir = testing::fresh_output_dir("snapshot_" + task);
    core::write_scene_bundle(dir, written);
    const core::SceneBundle read = core::read_scene_bundle(dir);
    EXPECT_EQ(read.task, task);
    EXPECT_EQ(read.instruction, written.instruction);
    EXPECT_FALSE(read.instruction.empty());
    EXPECT_EQ(cv::norm(read.rgb, written.rgb, cv::NORM_INF), 0.0) << task;
    // Depth is already on the 1 mm grid, so the 16-bit PNG keeps it exactly.
    EXPECT_LT(cv::norm(read.depth_m, written.depth_m, cv::NORM_INF), 1e-6) << task;
    EXPECT_EQ(read.intrinsics.width, 320);
    EXPECT_DOUBLE_EQ(read.intrinsics.fx, written.intrinsics.fx);
    EXPECT_DOUBLE_EQ(read.intrinsics.cy, written.intrinsics.cy);
    EXPECT_TRUE(read.T_base_camera.isApprox(written.T_base_camera, 1e-12));
    ASSERT_EQ(read.parts.size(), written.parts.size()) << task;
    ASSERT_GE(read.parts.size(), 2u) << task;
    for (size_t i = 0; i < read.parts.size(); ++i) {
      EXPECT_EQ(read.parts[i].name, written.parts[i].name);
      EXPECT_EQ(cv::norm(read.parts[i].mask, written.parts[i].mask, cv::NORM_INF), 0.0);
    }
  }
}

TEST(Snapshot, MasksCoverExactlyThePartGeoms) {
  Twin twin(testing::noiseless(test_options("pouring", LayoutLevel::kFixed, 1, 320, 240)));
  const RenderedFrame frame = twin.render();
  const auto masks = twin.part_masks(frame, "cup");
  ASSERT_EQ(masks.size(), 3u);
  const auto& object = twin.task().scene().objects.front();
  for (size_t p = 0; p < masks.size(); ++p) {
    std::vector<int> ids;
    for (const auto& geom : object.parts[p].geoms)
      ids.push_back(mj_name2id(twin.model(), mjOBJ_GEOM, geom.c_str()));
    int inside = 0;
    for (int v = 0; v < frame.geom_ids.rows; ++v)
      for (int u = 0; u < frame.geom_ids.cols; ++u) {
        const bool of_part =
            std::find(ids.begin(), ids.end(), frame.geom_ids.at<int>(v, u)) != ids.end();
        ASSERT_EQ(masks[p].mask.at<unsigned char>(v, u) != 0, of_part);
        inside += of_part;
      }
    EXPECT_GT(inside, 10) << object.parts[p].part;
  }
  // The parts are disjoint and the observation's masks equal them.
  EXPECT_EQ(cv::countNonZero(masks[0].mask & masks[1].mask), 0);
  const core::SceneBundle bundle = twin.observation();
  ASSERT_EQ(bundle.parts.size(), 3u);
  EXPECT_EQ(cv::norm(bundle.parts[2].mask, masks[2].mask, cv::NORM_INF), 0.0);
}

}  // namespace
}  // namespace gv2r::sim
