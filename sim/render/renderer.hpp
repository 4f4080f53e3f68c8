#pragma once
// Offscreen RGB-D + segmentation rendering of a MuJoCo camera through OSMesa. One renderer
// owns one OpenGL context and can render any number of frames of any mjData of its model.

#include <mujoco/mujoco.h>

#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "sim/render/osmesa_context.hpp"

namespace gv2r::sim {

struct RenderOptions {
  bool show_robot = true;    ///< false hides geom group kRobotGeomGroup (robot-free frames)
  bool depth = true;         ///< read and convert the depth buffer
  bool segmentation = true;  ///< second pass with per-geom id colours
};

/// One rendered view, rows top-down (image convention), ground truth (no sensor noise).
struct RenderedFrame {
  cv::Mat rgb;       ///< CV_8UC3, BGR order in memory
  cv::Mat depth_m;   ///< CV_32F metric z-depth along the optical axis, 0 where nothing is drawn
  cv::Mat geom_ids;  ///< CV_32S MuJoCo geom id per pixel, -1 where no geom is drawn
};

class Renderer {
 public:
  /// A renderer of camera `camera_name` of `model` at width x height, which must not exceed
  /// the model's offscreen buffer (<visual><global offwidth offheight/>). The model's
  /// textures are uploaded now: install procedural textures before constructing.
  /// Throws std::runtime_error on a missing camera, bad size or OpenGL failure.
  Renderer(const mjModel* model, const std::string& camera_name, int width, int height);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Renders the state in `data` (positions must be current: mj_kinematics or later).
  RenderedFrame render(const mjData* data, const RenderOptions& options = {});

  int width() const { return width_; }
  int height() const { return height_; }

 private:
  struct SceneDeleter {
    void operator()(mjvScene* scene) const noexcept;
  };
  struct ContextDeleter {
    void operator()(mjrContext* context) const noexcept;
  };
  const mjModel* model_;
  int width_, height_;
  OsMesaContext gl_;  // destroyed after the MuJoCo render objects below
  std::unique_ptr<mjvScene, SceneDeleter> scene_;
  std::unique_ptr<mjrContext, ContextDeleter> context_;
  mjvCamera camera_;
  mjvOption option_;
  std::vector<unsigned char> rgb_buffer_;
  std::vector<float> depth_buffer_;
};

}  // namespace gv2r::sim
