#include "sim/tasks/task_support.hpp"

#include "sim/model/mujoco_handles.hpp"

namespace gv2r::sim {

TextureSpec object_texture(const std::string& object, const std::vector<Rgb>& bases,
                           const TaskParams& params, Random& random) {
  TextureSpec spec;
  spec.name = "tex/" + object;
  spec.seed = Random::derive(params.seed, 7 + random.index(1 << 30));
  spec.base_rgb = bases[random.index(static_cast<int>(bases.size()))];
  // One more draw (it picked an accent colour when the twin had its own texture generator),
  // kept so that every (task, level, seed) keeps the layout it had.
  random.index(6);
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
