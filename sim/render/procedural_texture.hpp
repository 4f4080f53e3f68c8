#pragma once
// The twin's procedural textures as MuJoCo cube textures (6 square faces of
// core::make_texture_face): the MJCF declares each as a flat builtin of the right size and
// install_procedural_textures() overwrites its pixels in the compiled model before any render
// context uploads it.

#include <mujoco/mujoco.h>

#include <vector>

#include "core/synthetic/procedural_texture.hpp"
#include "sim/model/xml_node.hpp"

namespace gv2r::sim {

using core::TextureSpec;
using core::TextureStyle;

/// The <texture> and <material> MJCF assets of `spec` (material name == texture name).
std::vector<XmlNode> texture_assets(const TextureSpec& spec);

/// Overwrites the pixels of every texture in `specs` in the compiled model. Throws
/// std::runtime_error when a texture is missing or has the wrong size.
void install_procedural_textures(mjModel* model, const std::vector<TextureSpec>& specs);

}  // namespace gv2r::sim
