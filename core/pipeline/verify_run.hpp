#pragma once
// Stages 1-2 on files or in-memory videos: anchors from the observation, tracking of every
// candidate, rigid-geometric verification, selection and the smoothed base-frame motion.
// This is what `genvid2robot verify` runs and what the full pipeline calls.

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/anchors/anchor_set.hpp"
#include "core/config/config.hpp"
#include "core/io/scene_bundle.hpp"
#include "core/io/video_source.hpp"
#include "core/verify/verification_result.hpp"

namespace gv2r::core {

struct VerifyTimings {
  double anchors_s = 0.0;
  double tracking_s = 0.0;  ///< decoding + tracking of all candidates
  double pnp_s = 0.0;       ///< per-frame PnP/RANSAC, statistics and selection
  /// Drawing and encoding the overlay videos, in a thread of its own beside the next
  /// candidate's decoding and tracking (so not all of it adds to total_s).
  double overlay_s = 0.0;
  double total_s = 0.0;
};

struct VerifyRunOptions {
  /// Where anchors.json, anchors_overlay.png, result.json, config.yaml and overlays/<name>.mp4
  /// go; empty = write nothing.
  std::filesystem::path out_dir;
  bool write_overlays = true;
  /// Folder of external tracks (<name>.tracks.npy + .visibility.npy); switches the tracker to
  /// `external`. Empty = use the configured tracker.
  std::filesystem::path tracks_dir;
};

struct VerifyRun {
  VerificationResult result;
  VerifyTimings timings;
};

/// Opens candidate i on demand (so only one decoder is alive at a time).
using VideoOpener = std::function<VideoSource(size_t index)>;

/// Runs Phases 1-3 over `count` candidates opened by `open`. Throws InputError on bad input.
VerifyRun run_verify(const SceneBundle& scene, size_t count, const VideoOpener& open,
                     const Config& config, const VerifyRunOptions& options);

/// The same over the candidates of a directory (docs/architecture.md "Candidates").
VerifyRun run_verify(const SceneBundle& scene, const std::filesystem::path& candidates_dir,
                     const Config& config, const VerifyRunOptions& options);

}  // namespace gv2r::core
