#pragma once
// Seeded procedural textures generated in code (no image files), so that point tracking has
// texture to follow: one generator for the twin's objects and table (sim/render wraps its faces
// into MuJoCo cube textures) and for the synthetic test scenes. Deterministic on every platform
// (core::Random).

#include <array>
#include <cstdint>
#include <opencv2/core.hpp>
#include <string>

namespace gv2r::core {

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

/// A size x size CV_8UC3 (BGR) kBlobs texture around `base_bgr` (its accents a darker shade of
/// it), for the synthetic scenes; the same seed gives the same image.
cv::Mat make_procedural_texture(int size, uint64_t seed, const cv::Scalar& base_bgr);

}  // namespace gv2r::core
