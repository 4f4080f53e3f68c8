#pragma once
// Seeded procedural textures generated in code (no image files), so that point tracking has
// texture to follow. Each texture is a MuJoCo cube texture (6 square faces); the MJCF declares
// it as a flat builtin of the right size and install_procedural_textures() overwrites its
// pixels in the compiled model before any render context uploads it.

#include <mujoco/mujoco.h>

#include <array>
#include <cstdint>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "sim/model/xml_node.hpp"

namespace gv2r::sim {

enum class TextureStyle {
  kBlobs,  ///< base colour with many sharp-edged discs, bars and speckles (trackable objects)
  kWood,   ///< low-contrast grain stripes (table)
};

struct TextureSpec {
  std::string name;  ///< MJCF texture name; the material is named the same
  std::uint64_t seed = 0;
  std::array<double, 3> base_rgb{0.8, 0.8, 0.8};    ///< [0,1]
  std::array<double, 3> accent_rgb{0.2, 0.2, 0.2};  ///< [0,1]
  TextureStyle style = TextureStyle::kBlobs;
  int face_size_px = 128;
};

/// One face (CV_8UC3, RGB order) of the texture; deterministic in (spec, face).
cv::Mat make_texture_face(const TextureSpec& spec, int face);

/// The <texture> and <material> MJCF assets of `spec` (material name == texture name).
std::vector<XmlNode> texture_assets(const TextureSpec& spec);

/// Overwrites the pixels of every texture in `specs` in the compiled model. Throws
/// std::runtime_error when a texture is missing or has the wrong size.
void install_procedural_textures(mjModel* model, const std::vector<TextureSpec>& specs);

}  // namespace gv2r::sim
