#include "sim/render/procedural_texture.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "sim/model/mujoco_handles.hpp"

namespace gv2r::sim {
namespace {

TEST(ProceduralTexture, IsDeterministicSeededAndTrackable) {
  TextureSpec spec;
  spec.name = "tex/test";
  spec.seed = 11;
  spec.base_rgb = {0.8, 0.8, 0.75};
  spec.accent_rgb = {0.1, 0.3, 0.8};
  const cv::Mat a = make_texture_face(spec, 0);
  ASSERT_EQ(a.type(), CV_8UC3);
  ASSERT_EQ(a.rows, 128);
  EXPECT_EQ(cv::norm(a, make_texture_face(spec, 0), cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(a, make_texture_face(spec, 1), cv::NORM_L1), 0.0);
  TextureSpec other = spec;
  other.seed = 12;
  EXPECT_GT(cv::norm(a, make_texture_face(other, 0), cv::NORM_L1), 0.0);
  // Trackable: plenty of strong corners, not a flat colour.
  cv::Mat grey;
  cv::cvtColor(a, grey, cv::COLOR_RGB2GRAY);
  std::vector<cv::Point2f> corners;
  cv::goodFeaturesToTrack(grey, corners, 200, 0.05, 4.0);
  EXPECT_GT(corners.size(), 30u);
}

TEST(ProceduralTexture, IsInstalledIntoTheCompiledModel) {
  TextureSpec spec;
  spec.name = "tex/box";
  spec.seed = 3;
  spec.face_size_px = 32;
  XmlNode root("mujoco");
  XmlNode& asset = root.add("asset");
  for (const auto& node : texture_assets(spec)) asset.add(node);
  root.add("worldbody")
      .add("geom")
      .set("type", "box")
      .set("size", "0.1 0.1 0.1")
      .set("material", spec.name);
  ModelPtr model = load_model_from_xml(root.to_string());
  install_procedural_textures(model.get(), {spec});
  const int id = require_id(model.get(), mjOBJ_TEXTURE, spec.name);
  const cv::Mat face2 = make_texture_face(spec, 2);
  const unsigned char* pixels = model->tex_rgb + model->tex_adr[id] + 3 * 2 * 32 * 32;
  EXPECT_EQ(std::memcmp(pixels, face2.data, 3 * 32 * 32), 0);
  TextureSpec wrong = spec;
  wrong.face_size_px = 64;
  EXPECT_THROW(install_procedural_textures(model.get(), {wrong}), std::runtime_error);
}

}  // namespace
}  // namespace gv2r::sim
