#include "sim/tasks/task_support.hpp"

#include "sim/model/mujoco_handles.hpp"

namespace gv2r::sim {

TextureSpec object_texture(const std::string& object, const std::vector<Rgb>& bases,
                           const TaskParams& params, core::Random& random) {
  static const std::vector<Rgb> accents = {{0.85, 0.15, 0.10}, {0.10, 0.35, 0.85},
                                           {0.10, 0.60, 0.25}, {0.95, 0.75, 0.10},
                                           {0.55, 0.15, 0.65}, {0.10, 0.10, 0.12}};
  TextureSpec spec;
  spec.name = "tex/" + object;
  spec.seed = core::Random::derive(params.seed, 7 + random.index(1 << 30));
  spec.base_rgb = bases[random.index(static_cast<int>(bases.size()))];
  spec.accent_rgb = accents[random.index(static_cast<int>(accents.size()))];
  spec.face_size_px = params.texture_size_px;
  return spec;
}

void add_texture(TaskScene& scene, const TextureSpec& texture) {
  for (auto& node : texture_assets(texture)) scene.assets.push_back(std::move(node));
  scene.textures.push_back(texture);
}

int task_body(const mjModel* model, const std::string& name) {
  return require_id(model, mjOBJ_BODY, name);
}

}  // namespace gv2r::sim
