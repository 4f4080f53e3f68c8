#pragma once
// A synthetic RGB-D scene the project generates itself: a textured box in front of a textured
// wall, rendered exactly by plane homographies (no GPU, no MuJoCo). Used by tests, the
// benchmark and the demo to exercise Phases 1-3 with known ground-truth motion.
//
// Frames: the camera is the OpenCV camera of the observation; T_camera_object is the box pose.
// Candidate videos move the box by dT_camera(t): T_camera_object(t) = dT_camera(t)
// T_camera_object(0), the same relative anchor-set motion the verifier recovers.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/geometry/camera.hpp"
#include "core/geometry/pose.hpp"
#include "core/io/scene_bundle.hpp"

namespace gv2r::core {

struct RenderedFrame {
  cv::Mat rgb;      ///< CV_8UC3 BGR
  cv::Mat depth_m;  ///< CV_32F metres (every pixel valid: wall or box or occluder)
  cv::Mat part_id;  ///< CV_8U: 0 wall/occluder, 1 + face index for box faces
};

/// Per-frame distortions of the ideal rigid motion (all zero = a clean rigid candidate).
struct Distortion {
  /// Per face, a texture offset in face-local metres (x along the face's first axis, y along
  /// its second): the texture slides over the face, so parts move relative to each other.
  /// (Eigen vectors are not zeroed by value-initialisation: the constructor zeroes them.)
  std::array<Eigen::Vector2d, 6> face_texture_offset_m;
  /// Per face, a magnification of the texture about the face centre (1 = none): the texture
  /// stretches or shrinks over a face that keeps its shape, an elastic, non-rigid change.
  std::array<double, 6> face_texture_scale{1, 1, 1, 1, 1, 1};
  /// Per face, a rigid motion of the face itself in the object frame, applied before the box
  /// pose: parts of the object moving relative to each other (a lid hinging, a side sliding).
  std::array<Pose, 6> face_motion_object;
  /// An opaque disc drawn in front of everything (radius 0 = none), pixels.
  Eigen::Vector2d occluder_centre_px = Eigen::Vector2d::Zero();
  double occluder_radius_px = 0.0;

  Distortion() {
    face_texture_offset_m.fill(Eigen::Vector2d::Zero());
    face_motion_object.fill(Pose::Identity());
  }
};

class TexturedBoxScene {
 public:
  static constexpr std::array<const char*, 6> kFaceNames = {"front",  "back", "top",
                                                            "bottom", "left", "right"};

  /// Box of the given full size (metres) at T_camera_object, textures from `seed`.
  TexturedBoxScene(const Intrinsics& intrinsics, const Eigen::Vector3d& box_size_m,
                   const Pose& T_camera_object, double wall_depth_m, uint64_t seed);

  const Intrinsics& intrinsics() const { return intrinsics_; }
  const Pose& T_camera_object() const { return T_camera_object_; }

  /// Renders the box at dT_camera * T_camera_object(0) with the given distortion.
  RenderedFrame render(const Pose& dT_camera, const Distortion& distortion = {}) const;

  /// The first observation as a scene bundle: rgb, 16-bit-exact depth, one mask per visible
  /// face (named by kFaceNames), `T_base_camera` as given, task "synthetic".
  SceneBundle observation(const Pose& T_base_camera) const;

 private:
  struct Face {
    Eigen::Vector3d centre_object, axis1_object, axis2_object, normal_object;
    double half1, half2;
  };
  Intrinsics intrinsics_;
  Eigen::Vector3d half_extents_;
  Pose T_camera_object_;
  double wall_depth_m_;
  std::array<Face, 6> faces_;
  std::array<cv::Mat, 6> face_textures_;
  cv::Mat wall_texture_;
  cv::Mat occluder_texture_;
  cv::Mat ray_x_, ray_y_;  ///< (u - cx)/fx and (v - cy)/fy per pixel
};

/// Smooth demo/test motion dT_camera(t): rotation about `axis` through `pivot_camera` up to
/// `max_angle_rad` plus translation up to `max_translation_m` (camera frame), eased in and out
/// over `frames` frames (frame 0 = identity).
std::vector<Pose> eased_motion(int frames, const Eigen::Vector3d& pivot_camera,
                               const Eigen::Vector3d& axis, double max_angle_rad,
                               const Eigen::Vector3d& max_translation_m);

}  // namespace gv2r::core
