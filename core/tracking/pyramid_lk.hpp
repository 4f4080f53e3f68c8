#pragma once
// Pyramidal translation-only Lucas-Kanade between two frame pyramids (Bouguet's scheme, in the
// inverse-compositional form: the gradients of a window of the source frame, coarse to fine),
// and the forward-backward check built on it. Works on local windows only, so a frame costs
// its gray pyramid and nothing per pixel beyond that.

#include <opencv2/core.hpp>
#include <vector>

#include "core/tracking/frame_pyramid.hpp"

namespace gv2r::core {

struct PyramidLkOptions {
  int window_px = 21;            ///< window side (odd), pixels at every level
  int max_level = 3;             ///< coarsest level used (capped by the pyramids)
  int max_iterations = 30;       ///< per level
  double epsilon_px = 0.03;      ///< stop when an update is smaller than this (level pixels)
  double min_eigenvalue = 0.01;  ///< least mean structure-tensor eigenvalue (gray^2/px^2)
};

/// A point's LK windows in one frame at every pyramid level (intensities, gradients and the
/// normal matrix), built once and usable to track the point into any number of other frames.
class LkWindow {
 public:
  /// Samples the windows of `frame` around `uv` (level-0 pixels) up to options.max_level.
  /// Reuses this object's buffers.
  void build(const FramePyramid& frame, const cv::Point2f& uv, const PyramidLkOptions& options);
  /// Tracks the point into `to` from `start` (level-0 pixels of `to`), coarse to fine. False
  /// when the point is lost (flat window at full resolution, centre left the image).
  bool track_into(const FramePyramid& to, const cv::Point2f& start, cv::Point2f& result,
                  const PyramidLkOptions& options) const;
  const cv::Point2f& uv() const { return uv_; }

 private:
  struct Level {
    std::vector<float> templ, gx, gy;  // window_px^2 each, row-major
    float mean_t = 0, sum_gx = 0, sum_gy = 0, sxx = 0, sxy = 0, syy = 0, det = 0;
    bool usable = false;
  };
  cv::Point2f uv_;
  bool inside_ = false;
  int top_ = -1;
  std::vector<Level> levels_;
};

/// Tracks the points `from_uv` (level-0 pixels of `from`) into `to`, starting from zero
/// motion. `found[i]` is false when a point could not be tracked (flat window, or its centre
/// left the image; beyond the border the image is taken as replicated). Mean brightness differences
/// between the windows are compensated. Outputs are resized to the input count.
void track_points_lk(const FramePyramid& from, const FramePyramid& to,
                     const std::vector<cv::Point2f>& from_uv, std::vector<cv::Point2f>& to_uv,
                     std::vector<unsigned char>& found, const PyramidLkOptions& options);

/// Forward-backward check: tracks `from_uv` into `to`, then those results back into `from`;
/// `fb_error_px[i]` = |back-tracked - from_uv[i]| (infinity when either pass lost the point).
/// A consistent match has an error near 0; an occluded or ambiguous one a large error.
void forward_backward_lk(const FramePyramid& from, const FramePyramid& to,
                         const std::vector<cv::Point2f>& from_uv, std::vector<cv::Point2f>& to_uv,
                         std::vector<float>& fb_error_px, const PyramidLkOptions& options);

/// The backward half of forward_backward_lk, for points whose position in `to` is already
/// known (e.g. refined against a template): tracks `to_uv` back into `from` and returns the
/// distance to `from_uv` (infinity when lost).
void backward_error_lk(const FramePyramid& from, const FramePyramid& to,
                       const std::vector<cv::Point2f>& from_uv,
                       const std::vector<cv::Point2f>& to_uv, std::vector<float>& fb_error_px,
                       const PyramidLkOptions& options);

}  // namespace gv2r::core
