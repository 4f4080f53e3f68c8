#pragma once
// Small helpers shared by the four task scenes.

#include <array>
#include <string>
#include <vector>

#include "core/common/random.hpp"
#include "sim/render/procedural_texture.hpp"
#include "sim/tasks/task.hpp"

namespace gv2r::sim {

using Rgb = std::array<double, 3>;

/// A blob texture for `object` whose base colour is drawn from `bases` and whose accent is a
/// random saturated colour, both from the scene seed.
TextureSpec object_texture(const std::string& object, const std::vector<Rgb>& bases,
                           const TaskParams& params, core::Random& random);

/// Adds the texture's assets to the scene and remembers it for installation.
void add_texture(TaskScene& scene, const TextureSpec& texture);

/// Body id, throwing std::runtime_error naming the task when absent.
int task_body(const mjModel* model, const std::string& name);

}  // namespace gv2r::sim
