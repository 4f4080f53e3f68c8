#pragma once
// Decoding a video file once, frame by frame, with FFmpeg's strictest error detection.
//
// A corrupted H.264 or MJPEG stream often decodes without an error: the decoder conceals the
// broken macroblocks by copying or interpolating neighbouring pixels, and a plain decoder
// (OpenCV's VideoCapture among them) hands the invented pixels on as an ordinary frame. Tracked
// anchors on such a frame move where the video never moved them, and a rigid-motion check can
// still accept the result. This decoder returns only frames reconstructed from the stream alone
// and stops at the first one it could not reconstruct.
//
// A frame is damaged when its packet is flagged corrupt by the demuxer (in the file's last
// packet: the file ends inside it, i.e. it is truncated), when the decoder refuses its packet
// (bitstream, buffer or CRC errors are fatal here), or when the decoder marks the decoded frame
// corrupt or records decode errors on it (concealment active, invalid bitstream, missing
// reference, failed slices). Damage the codec cannot detect (a bit flip that still parses as
// valid coefficients) is not found.
//
// Frames come out in presentation order as BGR images (CV_8UC3, bicubic colour conversion as
// OpenCV's FFmpeg backend does), turned upright when the stream carries a rotation of a multiple
// of 90 degrees. One decoding thread: damage is then attributed to the frame it belongs to.

#include <filesystem>
#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <string>

namespace gv2r::core {

struct VideoDamage {
  int frame = 0;       ///< index of the first damaged frame (frames decoded before it are clean)
  std::string reason;  ///< what the decoder reported, e.g. "the decoder concealed damaged blocks"
};

class StrictVideoDecoder {
 public:
  /// Opens the best video stream of `path`. Throws InputError "<path>: cannot be opened as a
  /// video" when FFmpeg cannot open the file, finds no video stream or no decoder for it.
  explicit StrictVideoDecoder(const std::filesystem::path& path);
  ~StrictVideoDecoder();
  StrictVideoDecoder(StrictVideoDecoder&&) noexcept;
  StrictVideoDecoder& operator=(StrictVideoDecoder&&) noexcept;
  StrictVideoDecoder(const StrictVideoDecoder&) = delete;
  StrictVideoDecoder& operator=(const StrictVideoDecoder&) = delete;

  enum class Status { frame, end, damaged };
  /// Decodes the next frame into `bgr` (a fresh buffer; skipped when null, e.g. to scan only)
  /// and its presentation time into `timestamp_ms` (NaN when the stream has none). `damaged`:
  /// damage() says where and why; nothing is decoded after it.
  Status next(cv::Mat* bgr, double& timestamp_ms);

  /// The frame count the container states (its index, or duration x frame rate as OpenCV
  /// estimates it), when it states one.
  std::optional<int> frame_count() const;
  std::optional<double> fps() const;
  /// Valid after next() returned `damaged`.
  const VideoDamage& damage() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

/// Decodes every frame of `path` without converting it. Returns the first damage found, or
/// nullopt for a stream that decodes cleanly, and nullopt too when FFmpeg cannot open the file
/// (opening is VideoSource's check, which names the file in its own error).
std::optional<VideoDamage> find_video_damage(const std::filesystem::path& path);

}  // namespace gv2r::core
