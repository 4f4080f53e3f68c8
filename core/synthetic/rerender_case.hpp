#pragma once
// An offline test case made from a REAL RGB-D frame: one object of the frame is re-rendered in
// 2.5D (core/synthetic/rgbd_rerender.hpp) under known motions (rerender_motions.hpp), written
// in the layout of `genvid2robot synth` so that `verify` reads it unchanged:
//   <out>/scene                  the frame at the observation size (scaled intrinsics, rgb
//                                INTER_AREA, depth INTER_NEAREST), the object's rendered
//                                pixels (its mask less flying edge pixels) as its only part
//   <out>/candidates/<kind>.mp4  one candidate video per requested kind
//   <out>/gt.json                {"candidates":[{name, kind, rigid, frames:[{t, dT_camera}]}]}
//
// Kinds: the rigid motions lift, tilt, pour, turn, approach (rigid: true); bend and stretch
// (rigid: false; dT_camera is the lift motion the part left of the hinge follows); occluded
// (the lift motion with a patch of real texture over most of the object from 30 % to 80 % of
// the video; rigid: false like synth's occluded candidate: the video does not show one
// verifiable motion throughout).
//
// Candidate cameras: the observation's camera scaled by `candidate_scale`, optionally at
// another aspect ratio. Framing `extend` keeps the whole observed view as the video's centred
// window of the observation's aspect and shows more scene around it (what verify expects with
// tracking.fit_mode=crop); `crop` cuts the centred window of the new aspect out of the view
// (what an image-to-video model that crops its input produces).

#include <filesystem>
#include <string>
#include <vector>

#include "core/geometry/camera.hpp"
#include "core/geometry/pose.hpp"

namespace gv2r::core {

enum class AspectFraming { extend, crop };

struct RerenderCaseOptions {
  std::filesystem::path scene_dir;  ///< the real observation, a scene bundle
  /// The object to move: "can", "plant" or "cloth_patch" (wateringcan_scene_objects.hpp).
  std::string object = "can";
  int observation_width = 640;
  int observation_height = 360;
  int candidate_scale = 1;  ///< candidate size = observation size x this (1 or 2)
  int aspect_width = 0;     ///< candidate aspect ratio W:H; 0:0 = the observation's
  int aspect_height = 0;
  AspectFraming framing = AspectFraming::extend;
  int frames = 60;
  double fps = 30.0;
  std::vector<std::string> kinds{"lift",     "tilt", "pour",    "turn",
                                 "approach", "bend", "stretch", "occluded"};
};

struct RerenderCase {
  std::filesystem::path scene_dir;       ///< <out>/scene
  std::filesystem::path candidates_dir;  ///< <out>/candidates
  Intrinsics observation;                ///< the camera of <out>/scene
  Intrinsics candidate;                  ///< the camera every candidate video is rendered with
  Pose T_base_camera = Pose::Identity();
};

/// The candidate camera for an observation camera (see the framing above). Throws InputError
/// for a scale below 1 or one aspect number zero and the other not.
Intrinsics candidate_intrinsics(const Intrinsics& observation, int scale, int aspect_width,
                                int aspect_height, AspectFraming framing);

/// Writes the case into `out`. Throws InputError for unreadable input, an unknown object or
/// kind, fewer than 2 frames or an observation size below 64x36.
RerenderCase write_rerender_case(const std::filesystem::path& out,
                                 const RerenderCaseOptions& options);

}  // namespace gv2r::core
