#include "core/synthetic/procedural_texture.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "core/common/random.hpp"

namespace gv2r::core {
namespace {

cv::Scalar to_scalar(const std::array<double, 3>& rgb, double gain = 1.0) {
  return cv::Scalar(std::clamp(rgb[0] * gain, 0.0, 1.0) * 255.0,
                    std::clamp(rgb[1] * gain, 0.0, 1.0) * 255.0,
                    std::clamp(rgb[2] * gain, 0.0, 1.0) * 255.0);
}

std::array<double, 3> mix(const std::array<double, 3>& a, const std::array<double, 3>& b,
                          double t) {
  return {a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t, a[2] + (b[2] - a[2]) * t};
}

// Smooth multiplicative shading: bilinear upsampling of a coarse random grid.
cv::Mat shading(int size, int cells, double amplitude, Random& random) {
  cv::Mat coarse(cells, cells, CV_32F);
  for (int r = 0; r < cells; ++r)
    for (int c = 0; c < cells; ++c)
      coarse.at<float>(r, c) = static_cast<float>(1.0 + amplitude * random.uniform(-1.0, 1.0));
  cv::Mat fine;
  cv::resize(coarse, fine, cv::Size(size, size), 0, 0, cv::INTER_CUBIC);
  return fine;
}

void apply_shading(cv::Mat& image, const cv::Mat& gain) {
  for (int r = 0; r < image.rows; ++r)
    for (int c = 0; c < image.cols; ++c) {
      auto& px = image.at<cv::Vec3b>(r, c);
      for (int k = 0; k < 3; ++k) px[k] = cv::saturate_cast<uchar>(px[k] * gain.at<float>(r, c));
    }
}

cv::Mat blobs_face(const TextureSpec& spec, Random& random) {
  const int size = spec.face_size_px;
  cv::Mat image(size, size, CV_8UC3, to_scalar(spec.base_rgb));
  apply_shading(image, shading(size, 5, 0.12, random));
  // Sharp-edged shapes give corners and gradients in every direction for KLT-like trackers.
  const int shapes = 40 + random.index(20);
  for (int i = 0; i < shapes; ++i) {
    // Mostly accent-coloured shapes, some near-black and near-white ones for contrast.
    const double kind = random.uniform();
    const double t = random.uniform(0.5, 1.0);
    const double gain = random.uniform(0.6, 1.3);
    const cv::Scalar colour = kind < 0.15 ? to_scalar({0.08, 0.08, 0.10}, gain)
                              : kind < 0.3
                                  ? to_scalar({0.97, 0.97, 0.95}, 1.0)
                                  : to_scalar(mix(spec.base_rgb, spec.accent_rgb, t), gain);
    const cv::Point centre(random.index(size), random.index(size));
    const double scale = random.uniform(0.025, 0.09) * size;
    switch (random.index(3)) {
      case 0:
        cv::circle(image, centre, static_cast<int>(scale), colour, cv::FILLED, cv::LINE_AA);
        break;
      case 1: {
        const cv::RotatedRect box(centre, cv::Size2f(scale * 2.2, scale * 0.8),
                                  static_cast<float>(random.uniform(0, 180)));
        cv::Point2f corners[4];
        box.points(corners);
        std::vector<cv::Point> polygon(corners, corners + 4);
        cv::fillConvexPoly(image, polygon, colour, cv::LINE_AA);
        break;
      }
      default:
        cv::ellipse(image, centre, cv::Size(static_cast<int>(scale), static_cast<int>(scale * 0.6)),
                    random.uniform(0, 180), 0, 360, colour, cv::FILLED, cv::LINE_AA);
    }
  }
  const int speckles = size * size / 150;
  for (int i = 0; i < speckles; ++i) {
    const cv::Scalar colour =
        random.uniform() < 0.5 ? to_scalar(spec.accent_rgb, 0.5) : to_scalar(spec.base_rgb, 1.3);
    cv::circle(image, cv::Point(random.index(size), random.index(size)), 1, colour, cv::FILLED);
  }
  return image;
}

cv::Mat wood_face(const TextureSpec& spec, Random& random) {
  const int size = spec.face_size_px;
  cv::Mat image(size, size, CV_8UC3);
  const double frequency = random.uniform(18.0, 26.0) * 2.0 * M_PI / size;
  const double phase = random.uniform(0, 2 * M_PI);
  const cv::Mat warp = shading(size, 4, 1.0, random);
  for (int r = 0; r < size; ++r)
    for (int c = 0; c < size; ++c) {
      const double grain = 0.5 + 0.5 * std::sin(frequency * r + 3.0 * warp.at<float>(r, c) + phase);
      const double t = 0.35 * grain + 0.05 * random.uniform();
      const auto rgb = mix(spec.base_rgb, spec.accent_rgb, t);
      image.at<cv::Vec3b>(r, c) = cv::Vec3b(cv::saturate_cast<uchar>(rgb[0] * 255.0),
                                            cv::saturate_cast<uchar>(rgb[1] * 255.0),
                                            cv::saturate_cast<uchar>(rgb[2] * 255.0));
    }
  return image;
}

}  // namespace

cv::Mat make_texture_face(const TextureSpec& spec, int face) {
  Random random(Random::derive(spec.seed, 100 + static_cast<std::uint64_t>(face)));
  return spec.style == TextureStyle::kWood ? wood_face(spec, random) : blobs_face(spec, random);
}

cv::Mat make_procedural_texture(int size, uint64_t seed, const cv::Scalar& base_bgr) {
  TextureSpec spec;
  spec.seed = seed;
  spec.base_rgb = {base_bgr[2] / 255.0, base_bgr[1] / 255.0, base_bgr[0] / 255.0};
  spec.accent_rgb = {0.35 * spec.base_rgb[0], 0.35 * spec.base_rgb[1], 0.35 * spec.base_rgb[2]};
  spec.face_size_px = size;
  cv::Mat bgr;
  cv::cvtColor(make_texture_face(spec, 0), bgr, cv::COLOR_RGB2BGR);
  return bgr;
}

}  // namespace gv2r::core
