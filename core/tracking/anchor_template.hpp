#pragma once
// An anchor's appearance in the real first frame I0, and its alignment into a later frame by
// inverse-compositional affine Lucas-Kanade (Baker & Matthews) against that fixed template.
//
// This is what keeps the built-in tracker free of accumulated drift: every frame's position is
// the optimum of a match against I0 itself, not a sum of frame-to-frame steps, so errors do
// not add up over the video. The affine warp follows the patch as the object turns or scales
// in the image. Each anchor is aligned on its own (no model couples anchors).
//
// An optional support mask (the object's mask in I0) restricts the template to the object's
// own pixels: a window that straddles the object's outline would otherwise also match the
// background, which does not move with the object, and pull the anchor back towards it.

#include <Eigen/Core>
#include <vector>

#include "core/tracking/frame_pyramid.hpp"

namespace gv2r::core {

/// Template offset -> frame pixel: x_frame = A * x_offset + b, level-0 pixels; b is the
/// anchor's position, A its local linear deformation (identity in I0).
struct AffineWarp {
  Eigen::Matrix2d A = Eigen::Matrix2d::Identity();
  Eigen::Vector2d b = Eigen::Vector2d::Zero();
};

struct TemplateAlignOptions {
  int max_iterations = 30;          ///< per pyramid level
  double epsilon_px = 0.03;         ///< stop when no window corner moves more than this (level px)
  double min_valid_fraction = 0.5;  ///< template pixels that must fall inside the frame
  /// Largest change of the linear part A during one alignment (Frobenius norm): a patch that
  /// must be sheared or scaled that much to match is a false match, not a motion.
  double max_deformation_change = 0.5;
};

struct TemplateAlignResult {
  bool converged = false;  ///< iterations settled (false: diverged, or left the image)
  double ncc = -1.0;       ///< zero-mean normalised correlation with the template at the end
  int iterations = 0;      ///< at the finest level
};

/// Immutable after construction; safe to share between threads (align() takes a workspace).
class AnchorTemplate {
 public:
  /// Per-call scratch buffers, so that aligning allocates nothing after the first call.
  struct Workspace {
    Eigen::VectorXf warped, error;
    std::vector<unsigned char> valid;
  };

  /// Samples a window_px x window_px patch (odd side) centred on `uv` (level-0 pixels of I0,
  /// sub-pixel) at every level of `first_frame`, with gradients and the Gauss-Newton Hessian.
  /// A level is usable when the smaller eigenvalue of its mean structure tensor (squared gray
  /// levels per pixel) reaches `min_texture` and the patch lies inside the image.
  /// With a `support` mask (CV_8U of I0's size, nonzero = object; empty = the whole window),
  /// only window pixels on the mask take part in the alignment, the texture test and the
  /// correlation; a level keeps at least kMinSupportFraction of its window on the mask.
  AnchorTemplate(const FramePyramid& first_frame, const Eigen::Vector2d& uv, int window_px,
                 double min_texture = 0.1, const cv::Mat& support = cv::Mat());

  /// Least fraction of the window a support mask must leave for a level to be usable.
  static constexpr double kMinSupportFraction = 0.25;

  /// The same template with the appearance `frame` shows under `warp` (the patch the frame
  /// has where `warp` maps the template), for tracking with an updated template; alignments
  /// against it keep this template's warp coordinates, and its support. Full resolution only
  /// (align it with coarsest_level 0). Not textured when that patch is flat or leaves the frame.
  AnchorTemplate resampled(const FramePyramid& frame, const AffineWarp& warp,
                           double min_texture = 0.1) const;

  /// Refines `warp` (level-0, in/out) so that the frame under it matches the template, from
  /// level `coarsest_level` down to level 0 (0 = full resolution only; needs a close start).
  /// Brightness gain and offset between I0 and the frame are compensated. Fails (converged
  /// false, `warp` unchanged) when the iterations diverge, under half of the window stays in
  /// the frame, or A would change by more than options.max_deformation_change.
  TemplateAlignResult align(const FramePyramid& frame, AffineWarp& warp, int coarsest_level,
                            const TemplateAlignOptions& options, Workspace& workspace) const;

  /// Zero-mean normalised correlation of the template with the frame under `warp` (level 0).
  double correlation(const FramePyramid& frame, const AffineWarp& warp, Workspace& workspace) const;

  /// False when the patch is too flat for LK to localise it (smallest gradient eigenvalue).
  bool textured() const { return textured_; }
  const Eigen::Vector2d& uv() const { return uv_; }
  int window_px() const { return window_px_; }

 private:
  struct Level {
    Eigen::VectorXf intensity;  // n values, row-major over the window
    Eigen::VectorXf centered;   // intensity - mean
    // n x 6: dT/dp at p = 0, minus its mean and its component along `centered` (the error
    // is normalised for gain and offset, so its Jacobian must be too)
    Eigen::Matrix<float, Eigen::Dynamic, 6> steepest;
    Eigen::Matrix<double, 6, 6> hessian;
    float mean = 0, stddev = 0;
    // Window pixels on the support mask (empty: all of them), and how many there are.
    std::vector<unsigned char> support;
    Eigen::VectorXf weight;  // the support as 0/1 weights (empty: all of the window)
    int support_count = 0;
    bool usable = false;
  };
  using Supports = std::vector<std::vector<unsigned char>>;
  // Per level, the window pixels that `mask` (I0 size) covers; empty when it covers all.
  Supports supports_from(const cv::Mat& mask, const Eigen::Vector2d& uv, int level_count) const;
  // Clears workspace.valid where the level's support is 0; returns the remaining count.
  int restrict_to_support(const Level& level, int valid, Workspace& workspace) const;
  // Mean, centring, normalised steepest descent and Hessian over the support of `level`.
  void finish_level(Level& level, double min_texture) const;
  // Samples the level image under the warp (level pixels); returns the in-image pixel count.
  int sample(const cv::Mat& image, const Eigen::Matrix2d& A, const Eigen::Vector2d& b,
             Workspace& workspace) const;
  // The Gauss-Newton gradient and Hessian of one iteration, under the brightness model
  // frame = gain * template + offset, from the patch in `workspace` (`valid` pixels in the
  // image). _full: every support pixel is in the image, the level's precomputed statistics and
  // Hessian hold (writes workspace.error); _partial: over the pixels that remain. False when
  // the patch (or, partial, the template there) is flat.
  bool normal_equations_full(const Level& level, int valid, Workspace& workspace,
                             Eigen::Matrix<float, 6, 1>& gradient,
                             Eigen::Matrix<double, 6, 6>& hessian) const;
  bool normal_equations_partial(const Level& level, int valid, const Workspace& workspace,
                                Eigen::Matrix<float, 6, 1>& gradient,
                                Eigen::Matrix<double, 6, 6>& hessian) const;
  // Gauss-Newton at one level; `ncc` gets the correlation of the last sampled patch.
  bool align_level(const cv::Mat& image, int level, Eigen::Matrix2d& A, Eigen::Vector2d& b,
                   const TemplateAlignOptions& options, Workspace& workspace, int& iterations,
                   double& ncc) const;
  double correlation_at(int level, int valid, const Workspace& workspace) const;
  AnchorTemplate() = default;
  // Samples the first `level_count` levels of `frame` under x -> A x + b (b in level-0 px),
  // on `supports` (per level; missing or empty = the whole window).
  void build(const FramePyramid& frame, const Eigen::Matrix2d& A, const Eigen::Vector2d& b,
             double min_texture, int level_count, const Supports& supports = {});

  Eigen::Vector2d uv_;
  int window_px_ = 0;
  int radius_ = 0;
  bool textured_ = false;
  std::vector<Level> levels_;
};

}  // namespace gv2r::core
