#pragma once
// Finding damage a video decoder hides. A corrupted H.264 or MJPEG stream often decodes without
// an error: the decoder conceals the broken macroblocks by copying or interpolating
// neighbouring pixels, and OpenCV hands the invented pixels on as an ordinary frame. Tracked
// anchors on such a frame move where the video never moved them, and a rigid-motion check can
// still accept the result. This module decodes the whole stream once with FFmpeg's strictest
// error detection and reports the first frame the decoder could not reconstruct from the
// stream alone.
//
// A frame is damaged when its packet is flagged corrupt by the demuxer, when the decoder
// refuses its packet (bitstream, buffer or CRC errors are fatal here), or when the decoder
// marks the decoded frame corrupt or records decode errors on it (concealment active, invalid
// bitstream, missing reference, failed slices). Frame indices count decoded frames in
// presentation order from 0, as VideoSource::read() does. Damage the codec cannot detect
// (a bit flip that still parses as valid coefficients) is not found.

#include <filesystem>
#include <optional>
#include <string>

namespace gv2r::core {

struct VideoDamage {
  int frame = 0;       ///< index of the first damaged frame (frames decoded before it are clean)
  std::string reason;  ///< what the decoder reported, e.g. "decoder concealed errors"
};

/// Decodes every frame of the best video stream of `path`. Returns the first damage found, or
/// nullopt for a stream that decodes cleanly. Returns nullopt too when FFmpeg cannot open the
/// file at all: opening is VideoSource's check, which names the file in its own error.
std::optional<VideoDamage> find_video_damage(const std::filesystem::path& path);

}  // namespace gv2r::core
