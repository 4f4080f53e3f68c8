#pragma once
// The RGB-D observation as grasping sees it: the object's visible surface points with normals
// (a local plane fit to the depth, or the silhouette where the surface turns away from the
// camera: the mask edge, and occluding contours inside the mask where a part is in front of a
// farther one, e.g. a knob before its lid; mask pixels far behind the object's median depth
// are background and dropped), the supporting table plane, and a single-view occupancy test of
// the scene used for gripper collision checks. Built once per observation and shared by the
// sampler and the selector.
//
// Frames: points and normals are stored in the base frame (T_base_camera from the bundle).
// Units: metres, pixels.

#include <Eigen/Core>
#include <cstdint>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "core/config/config.hpp"
#include "core/geometry/camera.hpp"
#include "core/geometry/pose.hpp"
#include "core/io/scene_bundle.hpp"

namespace gv2r::core {

struct GraspSceneOptions {
  double normal_radius_m = 0.005;      ///< radius of the local plane fit giving depth normals
  double max_depth_jump_m = 0.01;      ///< neighbours farther apart in depth are across an edge
  int silhouette_band_px = 3;          ///< mask pixels this close to the mask edge, or to a
                                       ///< farther pixel across a depth jump (max_depth_jump_m),
                                       ///< use the silhouette normal (surface seen edge-on)
  double surface_tolerance_m = 0.004;  ///< occupancy: within this of the depth is the surface
  double obstacle_thickness_m = 0.03;  ///< occluded space behind non-object surfaces that is
                                       ///< still considered solid
  double object_max_depth_m = 0.3;     ///< occluded space behind the object considered object
  int max_object_points = 3000;        ///< the object surface is subsampled to at most this many
  double table_inlier_m = 0.006;       ///< RANSAC inlier distance of the table plane
  double table_max_tilt_deg = 25.0;    ///< the table normal must be this close to base +z
  uint64_t seed = 0;

  /// Reads the `grasp` section. Throws InputError.
  static GraspSceneOptions from_config(const Config& config);
  /// Member-wise (the defaults test compares from_config(defaults) with X{}).
  bool operator==(const GraspSceneOptions&) const = default;
};

/// A plane n . p = offset in the base frame, n unit and pointing up (away from the table).
struct Plane {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double offset = 0.0;
  double signed_distance(const Eigen::Vector3d& p) const { return normal.dot(p) - offset; }
};

struct SurfacePoint {
  Eigen::Vector3d p_base;
  Eigen::Vector3d n_base;  ///< outward unit normal (towards free space); zero when unknown
  bool has_normal = false;
  bool silhouette = false;  ///< normal from the silhouette (mask edge or occluding contour)
  int u = 0, v = 0;
};

class GraspScene {
 public:
  /// depth_m: CV_32F metres (0 = invalid); object_mask: CV_8U nonzero = object, same size.
  /// Throws InputError when the sizes differ from the intrinsics or each other.
  GraspScene(const cv::Mat& depth_m, const Intrinsics& intrinsics, const Pose& T_base_camera,
             const cv::Mat& object_mask, const GraspSceneOptions& options);
  /// The bundle's depth, camera and the union of its part masks.
  static GraspScene from_bundle(const SceneBundle& bundle, const GraspSceneOptions& options);

  /// The object's visible surface (subsampled, deterministic for the seed).
  const std::vector<SurfacePoint>& object_points() const { return object_points_; }
  /// The supporting plane, when one was found near the object.
  const std::optional<Plane>& table() const { return table_; }

  /// Single-view occupancy of a base-frame point: occupied when it lies on the measured surface
  /// or in the occluded space just behind it (object_max_depth_m behind object pixels,
  /// obstacle_thickness_m behind other pixels). Points in front of the measured surface, out of
  /// view, or at pixels without depth are free.
  bool occupied(const Eigen::Vector3d& p_base) const;

  /// Calls visit(p_base, in_mask) for every measured scene point inside `box_base` (a box in
  /// the base frame), sampling every `stride` pixels.
  template <typename Visitor>
  void for_each_point_in_box(const Pose& T_base_box, const Eigen::Vector3d& size_m, int stride,
                             Visitor&& visit) const;

  const Pose& T_base_camera() const { return T_base_camera_; }
  const Intrinsics& intrinsics() const { return intrinsics_; }
  const cv::Mat& depth_m() const { return depth_m_; }
  const cv::Mat& object_mask() const { return mask_; }
  const GraspSceneOptions& options() const { return options_; }

 private:
  void compute_object_points();
  void fit_table();
  cv::Rect project_box(const Pose& T_camera_box, const Eigen::Vector3d& size_m) const;

  cv::Mat depth_m_;
  cv::Mat mask_;
  Intrinsics intrinsics_;
  Pose T_base_camera_;
  Pose T_camera_base_;
  GraspSceneOptions options_;
  std::vector<SurfacePoint> object_points_;
  std::optional<Plane> table_;
};

template <typename Visitor>
void GraspScene::for_each_point_in_box(const Pose& T_base_box, const Eigen::Vector3d& size_m,
                                       int stride, Visitor&& visit) const {
  const Pose T_camera_box = T_camera_base_ * T_base_box;
  const Pose T_box_camera = T_camera_box.inverse();
  const cv::Rect rect = project_box(T_camera_box, size_m);
  const Eigen::Vector3d half = 0.5 * size_m;
  for (int v = rect.y; v < rect.y + rect.height; v += stride) {
    const float* depth_row = depth_m_.ptr<float>(v);
    const uint8_t* mask_row = mask_.ptr<uint8_t>(v);
    for (int u = rect.x; u < rect.x + rect.width; u += stride) {
      const float d = depth_row[u];
      if (!(d > 0.0f)) continue;
      const Eigen::Vector3d p_camera = intrinsics_.back_project(u, v, d);
      const Eigen::Vector3d p_box = T_box_camera * p_camera;
      if ((p_box.cwiseAbs().array() <= half.array()).all())
        visit(T_base_camera_ * p_camera, mask_row[u] != 0);
    }
  }
}

}  // namespace gv2r::core
