#include "core/synthetic/procedural_texture.hpp"

#include <opencv2/imgproc.hpp>
#include <random>

namespace gv2r::core {

cv::Mat make_procedural_texture(int size, uint64_t seed, const cv::Scalar& base_bgr) {
  std::mt19937_64 rng(seed);
  cv::Mat accum(size, size, CV_32FC3, base_bgr);
  // Value noise at several octaves: random grids upsampled smoothly.
  double amplitude = 70.0;
  for (int cells = 4; cells <= size / 4; cells *= 2) {
    cv::Mat grid(cells, cells, CV_32FC3);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    for (int y = 0; y < cells; ++y)
      for (int x = 0; x < cells; ++x) grid.at<cv::Vec3f>(y, x) = {u(rng), u(rng), u(rng)};
    cv::Mat up;
    cv::resize(grid, up, cv::Size(size, size), 0, 0, cv::INTER_CUBIC);
    accum += up * amplitude;
    amplitude *= 0.75;
  }
  cv::Mat texture;
  accum.convertTo(texture, CV_8UC3);
  // Blobs give corners at several scales.
  std::uniform_int_distribution<int> pos(0, size - 1), radius(size / 64 + 1, size / 12 + 2),
      colour(0, 255);
  for (int i = 0; i < 40; ++i)
    cv::circle(texture, {pos(rng), pos(rng)}, radius(rng),
               cv::Scalar(colour(rng), colour(rng), colour(rng)), cv::FILLED, cv::LINE_AA);
  cv::GaussianBlur(texture, texture, cv::Size(3, 3), 0.8);
  return texture;
}

}  // namespace gv2r::core
