#include "sim/render/procedural_texture.hpp"

#include <cstring>
#include <stdexcept>

#include "sim/model/mujoco_handles.hpp"

namespace gv2r::sim {
std::vector<XmlNode> texture_assets(const TextureSpec& spec) {
  XmlNode texture("texture");
  texture.set("name", spec.name)
      .set("type", "cube")
      .set("builtin", "flat")
      .set("width", spec.face_size_px)
      .set("height", spec.face_size_px)
      .set("rgb1", "1 1 1");
  XmlNode material("material");
  material.set("name", spec.name)
      .set("texture", spec.name)
      .set("specular", 0.15)
      .set("shininess", 0.2);
  return {texture, material};
}

void install_procedural_textures(mjModel* model, const std::vector<TextureSpec>& specs) {
  for (const auto& spec : specs) {
    const int id = require_id(model, mjOBJ_TEXTURE, spec.name);
    const int width = model->tex_width[id];
    const int height = model->tex_height[id];
    if (width != spec.face_size_px || height != 6 * spec.face_size_px)
      throw std::runtime_error("texture " + spec.name +
                               " is not a cube texture of the declared size");
    unsigned char* pixels = model->tex_rgb + model->tex_adr[id];
    for (int face = 0; face < 6; ++face) {
      const cv::Mat image = core::make_texture_face(spec, face);
      for (int r = 0; r < width; ++r)
        std::memcpy(pixels + 3 * (static_cast<size_t>(face * width + r) * width), image.ptr(r),
                    3 * static_cast<size_t>(width));
    }
  }
}

}  // namespace gv2r::sim
