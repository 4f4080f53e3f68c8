#include "sim/render/renderer.hpp"

#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "sim/model/mujoco_handles.hpp"
#include "sim/model/robot_mjcf.hpp"

namespace gv2r::sim {

void Renderer::SceneDeleter::operator()(mjvScene* scene) const noexcept {
  mjv_freeScene(scene);
  delete scene;
}

void Renderer::ContextDeleter::operator()(mjrContext* context) const noexcept {
  mjr_freeContext(context);
  delete context;
}

Renderer::Renderer(const mjModel* model, const std::string& camera_name, int width, int height)
    : model_(model), width_(width), height_(height), gl_(width, height) {
  if (width <= 0 || height <= 0 || width > model->vis.global.offwidth ||
      height > model->vis.global.offheight)
    throw std::runtime_error("renderer: size " + std::to_string(width) + "x" +
                             std::to_string(height) + " exceeds the model's offscreen buffer");
  mjv_defaultCamera(&camera_);
  camera_.type = mjCAMERA_FIXED;
  camera_.fixedcamid = require_id(model, mjOBJ_CAMERA, camera_name);
  mjv_defaultOption(&option_);

  scene_.reset(new mjvScene);
  mjv_defaultScene(scene_.get());
  mjv_makeScene(model, scene_.get(), 2000);
  scene_->flags[mjRND_SHADOW] = 0;
  scene_->flags[mjRND_REFLECTION] = 0;
  scene_->flags[mjRND_SKYBOX] = 0;

  context_.reset(new mjrContext);
  mjr_defaultContext(context_.get());
  mjr_makeContext(model, context_.get(), mjFONTSCALE_100);
  mjr_setBuffer(mjFB_OFFSCREEN, context_.get());
  if (context_->currentBuffer != mjFB_OFFSCREEN)
    throw std::runtime_error("renderer: the offscreen framebuffer is not available");
  rgb_buffer_.resize(static_cast<size_t>(width) * height * 3);
  depth_buffer_.resize(static_cast<size_t>(width) * height);
}

Renderer::~Renderer() {
  // MuJoCo's GL objects must be released with their context current.
  try {
    gl_.make_current();
  } catch (...) {
  }
  context_.reset();
  scene_.reset();
}

RenderedFrame Renderer::render(const mjData* data, const RenderOptions& options) {
  gl_.make_current();
  option_.geomgroup[kRobotGeomGroup] = options.show_robot ? 1 : 0;
  mjv_updateScene(model_, const_cast<mjData*>(data), &option_, nullptr, &camera_, mjCAT_ALL,
                  scene_.get());
  const mjrRect viewport{0, 0, width_, height_};
  scene_->flags[mjRND_SEGMENT] = 0;
  scene_->flags[mjRND_IDCOLOR] = 0;
  mjr_render(viewport, scene_.get(), context_.get());
  mjr_readPixels(rgb_buffer_.data(), options.depth ? depth_buffer_.data() : nullptr, viewport,
                 context_.get());

  RenderedFrame frame;
  // OpenGL rows are bottom-up.
  const cv::Mat rgb_gl(height_, width_, CV_8UC3, rgb_buffer_.data());
  cv::Mat flipped;
  cv::flip(rgb_gl, flipped, 0);
  cv::cvtColor(flipped, frame.rgb, cv::COLOR_RGB2BGR);

  if (options.depth) {
    // MuJoCo 2.2.2 returns the standard [0,1] z-buffer: z = n / (1 - d (1 - n/f)).
    const double extent = model_->stat.extent;
    const double n = model_->vis.map.znear * extent;
    const double f = model_->vis.map.zfar * extent;
    frame.depth_m.create(height_, width_, CV_32F);
    for (int r = 0; r < height_; ++r) {
      const float* src = depth_buffer_.data() + static_cast<size_t>(height_ - 1 - r) * width_;
      float* dst = frame.depth_m.ptr<float>(r);
      for (int c = 0; c < width_; ++c) {
        const double d = src[c];
        dst[c] = d >= 1.0 ? 0.0f : static_cast<float>(n / (1.0 - d * (1.0 - n / f)));
      }
    }
  }

  if (options.segmentation) {
    scene_->flags[mjRND_SEGMENT] = 1;
    scene_->flags[mjRND_IDCOLOR] = 1;
    mjr_render(viewport, scene_.get(), context_.get());
    mjr_readPixels(rgb_buffer_.data(), nullptr, viewport, context_.get());
    scene_->flags[mjRND_SEGMENT] = 0;
    scene_->flags[mjRND_IDCOLOR] = 0;
    // Colour = segid + 1 (little-endian over r, g, b); segid indexes scene->geoms.
    frame.geom_ids.create(height_, width_, CV_32S);
    for (int r = 0; r < height_; ++r) {
      const unsigned char* src =
          rgb_buffer_.data() + static_cast<size_t>(height_ - 1 - r) * width_ * 3;
      int* dst = frame.geom_ids.ptr<int>(r);
      for (int c = 0; c < width_; ++c) {
        const int segid = src[3 * c] + 256 * src[3 * c + 1] + 65536 * src[3 * c + 2] - 1;
        int id = -1;
        if (segid >= 0 && segid < scene_->ngeom && scene_->geoms[segid].objtype == mjOBJ_GEOM)
          id = scene_->geoms[segid].objid;
        dst[c] = id;
      }
    }
  }
  return frame;
}

}  // namespace gv2r::sim
