#pragma once
// Seeded procedural textures (multi-scale value noise + coloured blobs) that give point
// trackers texture to follow. No image files are needed.

#include <cstdint>
#include <opencv2/core.hpp>

namespace gv2r::core {

/// A size x size CV_8UC3 texture around `base_bgr`; the same seed gives the same image.
cv::Mat make_procedural_texture(int size, uint64_t seed, const cv::Scalar& base_bgr);

}  // namespace gv2r::core
