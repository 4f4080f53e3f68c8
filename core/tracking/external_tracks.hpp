#pragma once
// External tracks (`tracking.tracker: external`): CoTracker's output saved with numpy next to
// the candidate (docs/architecture.md "Candidates"):
//   <name>.tracks.npy      [T, K, 2] float32/float64, C order: x then y in VIDEO pixels;
//   <name>.visibility.npy  [T, K]    float32/float64 in [0, 1], bool or uint8 (nonzero = seen),
// for the anchors in the order of anchors.json, T = the video's frame count.
// Positions are mapped to camera pixels with the video's VideoToCamera map; alpha is the
// visibility, and 0 where the mapped position is outside the camera image or not finite.

#include <filesystem>

#include "core/io/video_source.hpp"
#include "core/tracking/frame_callback.hpp"
#include "core/tracking/tracks.hpp"

namespace gv2r::core {

struct ExternalTrackFiles {
  std::filesystem::path tracks;      ///< <dir>/<name>.tracks.npy
  std::filesystem::path visibility;  ///< <dir>/<name>.visibility.npy
};

/// The two files for `video`: in `dir`, or when `dir` is empty in the folder holding the
/// video file or frame folder.
ExternalTrackFiles external_track_files(const VideoSource& video,
                                        const std::filesystem::path& dir = {});

/// Reads and validates both files, then streams `video` to its end (calling `on_frame` for
/// each frame) to know its exact frame count. Throws InputError naming the file when a file
/// is missing or unreadable, a dtype is not allowed (tracks: float32/float64; visibility:
/// float32/float64/bool/uint8), float visibility is outside [0, 1], or a shape is wrong
/// (tracks not [T, anchor_count, 2], visibility not [T, anchor_count], T not the video's
/// frame count); the message gives the expected and the actual shape.
Tracks read_external_tracks(const ExternalTrackFiles& files, int anchor_count, VideoSource& video,
                            const FrameCallback& on_frame = {});

/// Writes `tracks` in the same format (float32; visibility = alpha), for videos of the camera's
/// size (video pixels = camera pixels): what read_external_tracks reads back. Creates the
/// folders. Throws InputError naming the file when it cannot be written.
void write_external_tracks(const ExternalTrackFiles& files, const Tracks& tracks);

}  // namespace gv2r::core
