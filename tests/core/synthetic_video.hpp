#pragma once
// Test fixtures for Phase 2: seeded procedural textures and videos of a textured object moved
// by known image-plane motions, so that every anchor's true pixel position is known exactly.
// (Header-only helper shared by the tracking tests; not a test itself.)

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <random>
#include <vector>

#include "core/anchors/anchor_set.hpp"

namespace gv2r::core::testing {

/// A seeded colour texture: noise at several scales plus random ellipses, lightly blurred, so
/// that every 21 px window has strong two-dimensional gradients.
inline cv::Mat procedural_texture(cv::Size size, uint32_t seed) {
  cv::RNG rng(seed);
  cv::Mat accum(size, CV_32FC3, cv::Scalar::all(0));
  for (const int cell : {4, 9, 23}) {
    cv::Mat coarse(std::max(2, size.height / cell), std::max(2, size.width / cell), CV_32FC3);
    rng.fill(coarse, cv::RNG::UNIFORM, cv::Scalar::all(0), cv::Scalar::all(1));
    cv::Mat up;
    cv::resize(coarse, up, size, 0, 0, cv::INTER_CUBIC);
    accum += up * (cell / 12.0);
  }
  cv::normalize(accum, accum, 0, 255, cv::NORM_MINMAX);
  cv::Mat texture;
  accum.convertTo(texture, CV_8UC3);
  const int blobs = size.area() / 900;
  for (int i = 0; i < blobs; ++i) {
    const cv::Point centre(rng.uniform(0, size.width), rng.uniform(0, size.height));
    const cv::Size axes(rng.uniform(2, 12), rng.uniform(2, 12));
    const cv::Scalar colour(rng.uniform(0, 256), rng.uniform(0, 256), rng.uniform(0, 256));
    cv::ellipse(texture, centre, axes, rng.uniform(0, 180), 0, 360, colour, cv::FILLED, cv::LINE_8);
  }
  cv::GaussianBlur(texture, texture, cv::Size(0, 0), 1.0);
  return texture;
}

/// Rotation by theta about `centre` followed by translation `shift` (image plane, pixels).
inline cv::Matx23d turn_about(double theta_rad, const cv::Point2d& centre,
                              const cv::Point2d& shift) {
  const double c = std::cos(theta_rad), s = std::sin(theta_rad);
  return cv::Matx23d(c, -s, centre.x + shift.x - (c * centre.x - s * centre.y),  //
                     s, c, centre.y + shift.y - (s * centre.x + c * centre.y));
}

inline Eigen::Vector2d apply(const cv::Matx23d& M, const Eigen::Vector2d& p) {
  return {M(0, 0) * p.x() + M(0, 1) * p.y() + M(0, 2), M(1, 0) * p.x() + M(1, 1) * p.y() + M(1, 2)};
}

/// A textured disc (the object) over a static textured background.
struct ObjectScene {
  cv::Size size{640, 480};
  cv::Point2d centre{320, 240};
  double radius = 150;
  uint32_t seed = 7;
  double noise_sigma = 2.0;  ///< per-frame Gaussian pixel noise, gray levels
};

/// A quarter-size scene (320x240) for tests that do not need the full image.
inline ObjectScene small_scene() {
  ObjectScene scene;
  scene.size = {320, 240};
  scene.centre = {160, 120};
  scene.radius = 80;
  return scene;
}

class ObjectRenderer {
 public:
  explicit ObjectRenderer(const ObjectScene& scene)
      : scene_(scene),
        background_(procedural_texture(scene.size, scene.seed)),
        object_(procedural_texture(scene.size, scene.seed + 1000)),
        mask_(scene.size, CV_8U, cv::Scalar(0)),
        rng_(scene.seed + 2000) {
    cv::circle(mask_, scene.centre, static_cast<int>(scene.radius), cv::Scalar(255), cv::FILLED);
  }

  /// The frame with the object moved by M (I0 object pixel -> frame pixel).
  cv::Mat render(const cv::Matx23d& M) {
    cv::Mat frame = background_.clone(), object, mask;
    cv::warpAffine(object_, object, M, scene_.size, cv::INTER_LINEAR, cv::BORDER_REFLECT);
    cv::warpAffine(mask_, mask, M, scene_.size, cv::INTER_NEAREST, cv::BORDER_CONSTANT);
    object.copyTo(frame, mask);
    if (scene_.noise_sigma > 0) {
      cv::Mat noise(scene_.size, CV_16SC3);
      rng_.fill(noise, cv::RNG::NORMAL, cv::Scalar::all(0), cv::Scalar::all(scene_.noise_sigma));
      cv::add(frame, noise, frame, cv::noArray(), CV_8UC3);
    }
    return frame;
  }

  /// `count` anchors spread over the object, at least `margin` px inside its rim (seeded).
  AnchorSet anchors(int count, double margin, uint32_t seed) const {
    std::mt19937 gen(seed);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    AnchorSet anchors;
    while (static_cast<int>(anchors.size()) < count) {
      const Eigen::Vector2d offset(unit(gen), unit(gen));
      if (offset.norm() > 1.0) continue;
      Anchor a;
      a.id = static_cast<int>(anchors.size());
      a.part = "body";
      a.uv = Eigen::Vector2d(scene_.centre.x, scene_.centre.y) + offset * (scene_.radius - margin);
      a.p_camera = Eigen::Vector3d(0, 0, 1);
      anchors.push_back(a);
    }
    return anchors;
  }

  cv::Mat& object_texture() { return object_; }

 private:
  ObjectScene scene_;
  cv::Mat background_, object_, mask_;
  cv::RNG rng_;
};

/// A video of the object: I0 = `first` (identity motion) and frames[t] under motion[t].
struct SyntheticVideo {
  cv::Mat first;
  std::vector<cv::Mat> frames;
  std::vector<cv::Matx23d> motion;  ///< I0 pixel -> frame t pixel, for object points
};

/// The object turns by `total_turn_rad` about its centre and shifts by `total_shift` over
/// `frame_count` frames (linearly); frame 0 is offset from I0 by `first_offset`.
inline SyntheticVideo turning_object_video(ObjectRenderer& renderer, const ObjectScene& scene,
                                           int frame_count, double total_turn_rad,
                                           cv::Point2d total_shift,
                                           cv::Point2d first_offset = {1.5, -1.0}) {
  SyntheticVideo video;
  video.first = renderer.render(cv::Matx23d(1, 0, 0, 0, 1, 0));
  for (int t = 0; t < frame_count; ++t) {
    const double s = frame_count > 1 ? static_cast<double>(t) / (frame_count - 1) : 0.0;
    const cv::Matx23d M =
        turn_about(total_turn_rad * s, scene.centre, first_offset + total_shift * s);
    video.motion.push_back(M);
    video.frames.push_back(renderer.render(M));
  }
  return video;
}

}  // namespace gv2r::core::testing
