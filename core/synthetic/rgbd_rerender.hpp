#pragma once
// Re-rendering a real RGB-D observation in 2.5D. The pixels of one object (a mask) are lifted
// to camera-frame 3D points with their depth, moved -- rigidly by dT_camera or by any per-point
// warp -- and drawn again, with a z-buffer, into a camera of any size (the observation's
// camera scaled, or shifted to another aspect ratio) over the observation with the object
// removed. This turns one real frame into candidate videos with known motion.
//
// Conventions: p_camera(t) = dT_camera * p_camera(0) (core/geometry/pose.hpp, gt.json);
// output cameras share the observation's optical centre and axes and differ only in their
// intrinsics.
//
// The object's depth is cleaned first: holes inside the mask filled from neighbours, flying
// pixels at its edge dropped, then a 5x5 median (sensor spikes, quantisation staircase).
//
// Surface model: neighbouring object pixels whose four depths agree (no depth discontinuity)
// form a quad of two triangles; each triangle is rasterised in the output camera and carries
// the source pixel coordinates, so the colour is resampled bilinearly from the real image.
// There are no holes under magnification or rotation; a quad across a depth step is left out,
// so what the real camera never saw stays background. A pixel at a depth step or on no quad
// is drawn as a square of its magnified footprint, which closes the step where it does not
// open up (no parallax) and leaves the disocclusion where it does. The object is drawn over
// everything else (it is the thing that moves towards the viewer or is held up).

#include <Eigen/Core>
#include <functional>
#include <opencv2/core.hpp>
#include <vector>

#include "core/geometry/camera.hpp"
#include "core/geometry/pose.hpp"
#include "core/io/scene_bundle.hpp"

namespace gv2r::core {

/// Where the object point at p_camera0 (camera frame, t = 0) is at the rendered instant.
using PointWarp = std::function<Eigen::Vector3d(const Eigen::Vector3d& p_camera0)>;

struct RerenderParams {
  /// A mask pixel whose depth is more than this from the object's median depth is a flying
  /// pixel (or a hole); at the mask edge it is dropped, inside it is filled from neighbours.
  double max_depth_deviation_m = 0.10;
  int edge_band_px = 3;  ///< width of the mask edge band where flying pixels are dropped
  /// An edge-band pixel is also dropped when its depth differs by more than this fraction
  /// from the interior's depth grown into the band (a pixel mixing object and background).
  double edge_depth_step = 0.02;
  /// Four neighbouring pixels form a surface quad when max - min of their depths is below
  /// this fraction of their depth.
  double max_quad_depth_step = 0.03;
  int background_dilation_px = 3;  ///< the object's region grown by this before inpainting
  double inpaint_scale = 0.25;     ///< resolution (fraction of the source) of the inpainting
};

struct RerenderedFrame {
  cv::Mat rgb;       ///< CV_8UC3 BGR of the output camera's size
  cv::Mat coverage;  ///< CV_8U, 255 where the object is drawn
  cv::Mat depth_m;   ///< CV_32F, the drawn object's depth, 0 elsewhere
};

class RgbdRerenderer {
 public:
  /// `object_mask` (CV_8U, nonzero = object) of the scene's size. Throws InputError when the
  /// mask has the wrong size or holds fewer than 16 pixels with valid depth.
  RgbdRerenderer(const SceneBundle& scene, const cv::Mat& object_mask,
                 const RerenderParams& params = {});

  const Intrinsics& intrinsics() const { return K_; }
  /// The object's pixels that are rendered (flying edge pixels removed), CV_8U 0/255.
  const cv::Mat& object_mask() const { return mask_; }
  /// Object depth after hole filling (metres, 0 outside object_mask()).
  const cv::Mat& object_depth_m() const { return depth_; }
  /// Camera-frame points p_camera(0) of the object's pixels, row-major over object_mask().
  const std::vector<Eigen::Vector3d>& points() const { return points_; }
  const std::vector<cv::Point>& pixels() const { return pixels_; }
  Eigen::Vector3d centroid() const;
  /// The observation with the object removed (inpainted), of the scene's size.
  const cv::Mat& background() const { return background_; }

  /// The background seen by an output camera (borders replicated beyond the real image).
  cv::Mat background(const Intrinsics& K_out) const;

  /// The object moved rigidly: p_camera(t) = dT_camera * p_camera(0).
  RerenderedFrame render(const Pose& dT_camera, const Intrinsics& K_out) const;
  /// The object moved point by point (non-rigid bends, stretches).
  RerenderedFrame render(const PointWarp& warp, const Intrinsics& K_out) const;

 private:
  /// Surface quads and the points drawn as squares, from object_mask() and its depth.
  void build_surface(double max_quad_depth_step);

  Intrinsics K_;
  cv::Mat rgb_;
  cv::Mat mask_;
  cv::Mat depth_;
  cv::Mat background_;
  cv::Rect roi_;                  ///< bounding box of object_mask()
  std::vector<int> index_;        ///< per ROI pixel: index into points_, -1 = none
  std::vector<cv::Point> quads_;  ///< top-left ROI pixel of every surface quad
  std::vector<int> squares_;      ///< points at a depth step or on no quad, drawn as squares
  std::vector<Eigen::Vector3d> points_;
  std::vector<cv::Point> pixels_;
};

/// Pastes `patch` (CV_8UC3) over `frame` centred at `centre_px`, clipped at the borders.
void paste_patch(cv::Mat& frame, const cv::Mat& patch, const Eigen::Vector2d& centre_px);

}  // namespace gv2r::core
