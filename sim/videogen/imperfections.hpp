#pragma once
// The imperfections every generated candidate carries, clean or not: a real image-to-video
// model's output is never a clean render. Each is a seeded model with its strength in config
// `videogen.imperfections.*` (pixel sizes for a 640 px wide video, scaled with the width;
// sim/README.md gives the calibration and its sources):
//   wobble         a smooth non-rigid displacement of the object and its outline, bounded by
//                  wobble_px, slowly changing (period wobble_period_frames);
//   boil           texture boiling: a fine displacement of the object's texture, bounded by
//                  boil_px, drawn anew every frame;
//   flicker        the object's brightness scaled by 1 + flicker * N(0, 1) in every frame;
//   exposure drift each colour channel's gain drifts linearly to 1 +- exposure_drift at the
//                  last frame;
//   motion blur    the object smeared along its image motion over blur_shutter of the frame
//                  interval;
//   ghosting       frame interpolation from the model's native frame rate: frame t is blended
//                  with frame t-1 by its interpolation phase (none when native_fps >= fps);
//   camera jitter  a sub-pixel translation of the whole image, an AR(1) walk of RMS jitter_px;
//   compression    a JPEG round trip at jpeg_quality (0 = none), for the blocking and ringing of
//                  a low-bitrate video.
// Each candidate draws a quality factor in [quality_min, quality_max] that scales every
// strength, so some candidates are better than others. Frame 0 (the real first frame) is
// never changed. The defaults are all off (ImperfectionOptions{} renders clean candidates);
// assets/config/imperfect_video.yaml turns them on.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <utility>
#include <vector>

#include "core/config/config.hpp"
#include "sim/videogen/artifacts.hpp"

namespace gv2r::sim {

struct ImperfectionOptions {
  double wobble_px = 0.0;
  double wobble_period_frames = 24.0;
  double boil_px = 0.0;
  double flicker = 0.0;
  double exposure_drift = 0.0;
  double blur_shutter = 0.0;
  double native_fps = 30.0;
  double jitter_px = 0.0;
  int jpeg_quality = 0;
  double quality_min = 0.5, quality_max = 1.5;
  /// Reads section videogen.imperfections. Throws core::InputError for bad values.
  static ImperfectionOptions from_config(const core::Config& config);
  /// Every strength zero: candidates are clean renders (plus their gross artifacts).
  static ImperfectionOptions none();
  bool operator==(const ImperfectionOptions&) const = default;
};

/// A displacement field over the image, bounded by `amplitude` px: the sum of two plane waves
/// with seeded directions, spatial frequencies in [cycles_min, cycles_max] per `length` px and
/// phases, measured from `origin`. At time `phase` (radians) each wave is shifted by `phase`.
class WaveField {
 public:
  WaveField(std::uint64_t seed, double cycles_min, double cycles_max);
  /// Displacement at image point p.
  cv::Point2d at(const cv::Point2d& p, const cv::Point2d& origin, double length, double amplitude,
                 double phase) const;

 private:
  struct Wave {
    cv::Point2d frequency, direction;
    double phase = 0;
  };
  Wave waves_[2];
};

/// The imperfections of one candidate video: its seeded draws and the state carried from frame
/// to frame (jitter walk, previous frame, previous object centroid).
class CandidateImperfections {
 public:
  /// `fps`: the video's frame rate (ghosting compares it with options.native_fps).
  CandidateImperfections(const ImperfectionOptions& options, std::uint64_t seed, int frames,
                         double fps);
  /// Applies the object-level models (wobble, boil, flicker) to frame t, before the gross
  /// artifacts.
  void apply_to_object(int t, const ObjectRegion& region, cv::Mat& bgr) const;
  /// Applies the image-level models (blur, ghosting, exposure, jitter, compression) to frame t,
  /// after the gross artifacts; frames must come in order 0, 1, ...
  void apply_to_image(int t, const ObjectRegion& region, cv::Mat& bgr);
  /// The per-frame record for the ground truth: the jitter offset (px in a video `width` px
  /// wide), the channel gains and the ghosting weight.
  nlohmann::json frame_record(int t, int width) const;
  /// The candidate's draws (quality factor, scaled strengths, seeds) for the ground truth.
  nlohmann::json to_json() const;

  double quality() const { return quality_; }
  /// Jitter of frame t in units of the configured RMS (0 for frame 0).
  cv::Point2d jitter(int t) const { return jitter_.at(t); }
  /// Gain of channel c (B, G, R) at frame t.
  double gain(int t, int c) const;
  /// Weight of frame t-1 in frame t (ghosting).
  double ghost_weight(int t) const;
  /// Where apply_to_object moves the content at p, well inside the object, in frame t of a
  /// video `width` px wide: wobble plus boiling, px.
  cv::Point2d object_displacement(int t, const ObjectRegion& region, const cv::Point2d& p,
                                  int width) const;

 private:
  /// A strength in px for a kArtifactReferenceWidthPx wide video, for this candidate (quality
  /// factor) in a video `width` px wide.
  double scaled(double strength, int width) const;
  /// Smears the object along its image motion since the previous frame.
  void blur_motion(const ObjectRegion& region, cv::Mat& bgr) const;
  WaveField boiling_field(int t) const;
  /// The wobble and the boiling displacement at p.
  std::pair<cv::Point2d, cv::Point2d> displacements(int t, const ObjectRegion& region,
                                                    const cv::Point2d& p, int width,
                                                    const WaveField& boiling) const;

  ImperfectionOptions options_;
  std::uint64_t seed_;
  int frames_;
  double fps_;
  double quality_ = 1.0;
  double channel_drift_[3] = {0, 0, 0};
  std::vector<cv::Point2d> jitter_;
  std::vector<double> flicker_;
  WaveField wobble_;
  cv::Mat previous_;
  cv::Point2d previous_centroid_{-1, -1};
};

/// Whether a candidate's ground-truth record (CandidateImperfections::to_json) carries any
/// imperfection (a strength above 0 or compression).
bool carries_imperfections(const nlohmann::json& record);

}  // namespace gv2r::sim
