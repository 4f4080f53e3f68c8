#pragma once
// Phase 2 parameters: the `tracking` section of the config (assets/config/default.yaml).

#include <filesystem>
#include <string>

#include "core/config/config.hpp"
#include "core/io/video_source.hpp"

namespace gv2r::core {

/// Which tracker follows the anchors through a candidate.
enum class TrackerKind {
  lk,        ///< built-in drift-free LK: chained prediction, refined against O0 templates
  dis,       ///< OpenCV DIS dense flow, chained frame to frame (drifts; a baseline)
  external,  ///< CoTracker output saved with numpy next to the video
};

/// Parses "lk" | "dis" | "external"; throws InputError naming `what`.
TrackerKind parse_tracker_kind(const std::string& text,
                               const std::string& what = "tracking.tracker");
const char* tracker_kind_name(TrackerKind kind);

struct TrackingParams {
  TrackerKind tracker = TrackerKind::lk;
  int window_px = 21;                ///< LK window side and anchor template side, pixels (odd)
  int pyramid_levels = 3;            ///< coarse levels above full resolution (OpenCV maxLevel)
  int max_iterations = 30;           ///< LK iterations per pyramid level
  double epsilon_px = 0.03;          ///< LK convergence: update smaller than this, pixels
  double fb_max_error_px = 2.0;      ///< forward-backward error at which alpha reaches 0, pixels
  double min_template_ncc = 0.5;     ///< lk: template correlation at which alpha reaches 0
  double full_template_ncc = 0.8;    ///< lk: correlation at/above which the appearance term is 1
  double min_texture = 0.1;          ///< lk: least mean structure-tensor eigenvalue, gray^2/px^2
  int reacquire_neighbours = 6;      ///< lk: neighbours whose motion predicts a lost anchor
  double min_confidence = 0.5;       ///< alpha below this -> invisible in that frame (alpha 0)
  bool predict_turn = false;         ///< lk: predict each anchor's affine part at its last rate
  bool template_update = false;      ///< lk: also match the anchor's look in its last tracked frame
  bool mask_templates = true;        ///< lk: templates hold only the object mask's pixels
  std::string dis_preset = "fast";   ///< ultrafast | fast | medium
  FitMode fit_mode = FitMode::none;  ///< video aspect differs from the camera's
  double aspect_tolerance = kDefaultAspectTolerance;  ///< relative, see video_source.hpp
  /// external: folder holding `<name>.tracks.npy` / `<name>.visibility.npy`; empty = the
  /// folder of the video. Not a config key (the `--tracks DIR` option of `verify`).
  std::filesystem::path external_tracks_dir;

  /// Reads and validates the `tracking` section. Throws InputError naming the key when a value
  /// is out of range (window_px odd >= 5, pyramid_levels 0..8, max_iterations >= 1,
  /// epsilon_px > 0, fb_max_error_px > 0, 0 <= min_template_ncc < full_template_ncc <= 1,
  /// min_texture >= 0, reacquire_neighbours >= 2, min_confidence in [0, 1], aspect_tolerance in
  /// [0, 1)).
  static TrackingParams from_config(const Config& config);
  bool operator==(const TrackingParams&) const = default;
};

}  // namespace gv2r::core
