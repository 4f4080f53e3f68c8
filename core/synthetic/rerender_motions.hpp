#pragma once
// The motions a re-rendered test case puts an object through, expressed about the object's
// centroid and the scene's own directions so that they look physical: up is the support
// plane's normal, right and forward are the camera's x and z axes laid into that plane.
//
// Rigid motions (dT_camera per frame, frame 0 = identity, eased in and out):
//   lift      up 9 cm with a 6 deg tilt about the forward axis
//   tilt      lift 8 cm (first 40 %), then tilt 42 deg about the right axis (top towards the
//             camera), an out-of-plane rotation
//   pour      lift 8 cm and slide 8 cm towards the image centre (first 35 %), then tilt
//             115 deg about the forward axis through the object (its right side goes down)
//   turn      in-plane turn of 65 deg about the axis from the object to the camera, sliding
//             5 cm towards the image centre and 6 cm up
//   approach  towards the camera until it is at half its depth (2x image scale), ending on
//             the ray through the image centre
// Non-rigid warps (about the lift motion, which the part left of the hinge follows):
//   bend      points right of a hinge plane through the centroid (normal: right) turn by an
//             extra angle growing to 35 deg about the forward axis through the hinge
//   stretch   the object stretched along the right axis about its centroid, up to 1.4x

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry/camera.hpp"
#include "core/geometry/plane_fit.hpp"
#include "core/geometry/pose.hpp"
#include "core/synthetic/rgbd_rerender.hpp"

namespace gv2r::core {

/// The object's centroid and the directions motions are built from (camera frame, unit).
struct MotionFrame {
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  Eigen::Vector3d up = -Eigen::Vector3d::UnitY();
  Eigen::Vector3d right = Eigen::Vector3d::UnitX();
  Eigen::Vector3d forward = Eigen::Vector3d::UnitZ();
  Intrinsics K;  ///< the camera the object was observed with
};

/// The frame of `centroid` seen by K; without a support plane, up is the camera's -y.
MotionFrame make_motion_frame(const Eigen::Vector3d& centroid, const Intrinsics& K,
                              const std::optional<Plane>& support);

std::vector<std::string> rigid_motion_names();     ///< lift, tilt, pour, turn, approach
std::vector<std::string> nonrigid_motion_names();  ///< bend, stretch

/// dT_camera of the named rigid motion for frames 0..frames-1. Throws InputError for a name
/// not in rigid_motion_names().
std::vector<Pose> rigid_motion(const std::string& name, const MotionFrame& frame, int frames);

/// The named non-rigid warp at progress s in [0, 1] on top of the rigid `base` pose of that
/// instant. Throws InputError for a name not in nonrigid_motion_names().
PointWarp nonrigid_warp(const std::string& name, const MotionFrame& frame, const Pose& base,
                        double s);

}  // namespace gv2r::core
