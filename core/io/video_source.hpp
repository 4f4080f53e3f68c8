#pragma once
// Candidate videos (docs/architecture.md "Candidates"): listing a candidates directory and reading
// one candidate frame by frame, mapped to the camera image size of the observation O0.
//
// A candidate is `<name>.<ext>` in a container FFmpeg decodes (.mp4 .avi .mov .mkv
// .webm .m4v) or a folder `<name>/` of frame images (.png .jpg .jpeg .bmp .tif .tiff .webp) in
// natural order (digit runs compare as numbers: 0.png, 1.png, 2.png, ..., 10.png). Frame 0 is the
// generated video's first frame and corresponds to O0.
//
// Size mapping: a video of the camera's size is passed through unchanged. Otherwise, when the
// aspect ratios agree within `aspect_tolerance` (relative, |a_video / a_camera - 1|, default
// 0.005, i.e. 0.5 %: rounding of any size >= 200 px), it is resized to the camera size. When
// they differ, the fit mode decides: `none` is an InputError, `resize` stretches the whole
// frame to the camera size, `crop` cuts the centred largest window of the camera's aspect and
// resizes it. Pixel centres sit at integer coordinates throughout (the OpenCV convention).

#include <Eigen/Core>
#include <filesystem>
#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

namespace gv2r::core {

class StrictVideoDecoder;

/// What to do with a candidate whose aspect ratio differs from the camera's.
enum class FitMode { none, resize, crop };

/// Parses "none" | "resize" | "crop"; throws InputError naming `what` (e.g. the config key).
FitMode parse_fit_mode(const std::string& text, const std::string& what = "tracking.fit_mode");
const char* fit_mode_name(FitMode mode);

/// Relative aspect-ratio difference below which a differently sized video is simply resized.
inline constexpr double kDefaultAspectTolerance = 0.005;

struct Candidate {
  std::string name;            ///< file stem or folder name ("c0" for c0.mp4 or c0/)
  std::filesystem::path path;  ///< the video file or the frame folder
  bool is_frame_folder = false;
};

/// The candidates in `dir`, sorted by name. Files that are neither videos nor folders holding
/// at least one frame image (.npy tracks, anchors.json, ...) are ignored. Throws InputError
/// naming `dir` when it does not exist, holds no candidate, or two candidates share a name.
std::vector<Candidate> list_candidates(const std::filesystem::path& dir);

/// The affine map between video pixels and camera pixels (x right, y down).
struct VideoToCamera {
  cv::Matx23d M = cv::Matx23d(1, 0, 0, 0, 1, 0);  ///< [u_cam v_cam]^T = M * [u_vid v_vid 1]^T
  Eigen::Vector2d apply(const Eigen::Vector2d& uv_video) const;
};

/// One candidate opened for streaming: frames are decoded one at a time and never twice.
/// Non-copyable (owns the decoder); movable. Not thread-safe (decode_ahead()'s thread is its
/// own business).
class VideoSource {
 public:
  /// Opens a video file or frame folder and decodes its first two frames (to validate it).
  /// `camera_size` is the size of the observation's images. Throws InputError naming the
  /// file when it cannot be opened, holds no frame, holds only one frame, has unreadable or
  /// differently sized frame images, has another aspect ratio and `fit` is `none`, or (video
  /// files) one of its first two frames is damaged or missing (read()'s rules).
  VideoSource(const std::filesystem::path& path, cv::Size camera_size, FitMode fit,
              double aspect_tolerance = kDefaultAspectTolerance);
  /// Opens a listed candidate (same rules).
  VideoSource(const Candidate& candidate, cv::Size camera_size, FitMode fit,
              double aspect_tolerance = kDefaultAspectTolerance);
  /// An in-memory candidate (e.g. frames rendered by the twin); `name` stands in for a file
  /// name in messages. Frames must be CV_8UC3 (BGR) or CV_8UC1 and all of one size; same
  /// validation and size mapping as files.
  VideoSource(std::vector<cv::Mat> frames, const std::string& name, cv::Size camera_size,
              FitMode fit, double aspect_tolerance = kDefaultAspectTolerance);
  ~VideoSource();
  VideoSource(VideoSource&&) noexcept;
  VideoSource& operator=(VideoSource&&) noexcept;
  VideoSource(const VideoSource&) = delete;
  VideoSource& operator=(const VideoSource&) = delete;

  /// Decodes the next frame into `frame_bgr` (CV_8UC3, BGR, camera size). Each frame gets its
  /// own buffer, so frames the caller keeps stay valid. Returns false at the end of the
  /// video. Throws InputError naming the file when a frame image of a folder cannot be read
  /// or has another size, and, for video files, at the first frame that is damaged in a way
  /// the decoder detects, even where it would conceal it ("frame N of M is damaged: ...",
  /// strict_video_decoder.hpp: no damaged frame is ever returned, the frames before it are
  /// clean), when the file ends before the frame count its container states ("stream shorter
  /// than its container says"), when a frame's size changes, or when a frame's timestamp
  /// precedes the previous frame's (non-monotone timestamps: the frame order is not the time
  /// order). Each frame is decoded once: the damage check costs no second decode.
  bool read(cv::Mat& frame_bgr);
  /// From now on a background thread decodes (and maps to the camera size) up to `depth`
  /// frames ahead of read(), so that decoding runs beside the caller's work on each frame.
  /// read() returns the same frames and throws the same errors at the same frame as without.
  /// Moving the source stops the thread; the frames it decoded are still returned first.
  void decode_ahead(int depth = 8);

  /// Number of frames when known before reading to the end: exact for frame folders and
  /// in-memory frames, the container's count for video files (normally exact for mp4; may be
  /// an estimate for streams without an index). A video file that decodes fewer frames than
  /// this is refused by read(); after read() returned false, the exact count is frames_read().
  std::optional<int> frame_count() const;
  /// Frames returned by read() so far (the index of the next frame).
  int frames_read() const { return frames_read_; }
  /// Frame rate from the container, when it has one (not for folders or memory).
  std::optional<double> fps() const;

  const std::string& name() const { return name_; }            ///< candidate name
  const std::filesystem::path& path() const { return path_; }  ///< file, folder or name
  cv::Size video_size() const { return video_size_; }          ///< decoded frame size
  cv::Size camera_size() const { return camera_size_; }
  /// Video pixel -> camera pixel (external tracks in video pixels need it).
  const VideoToCamera& video_to_camera() const { return video_to_camera_; }

 private:
  enum class Kind { video_file, frame_folder, memory };
  struct Ahead;  // decode_ahead()'s thread and its queue (video_source.cpp)
  // Owns it; moving stops the moved-from thread first (declared first: moved first).
  class AheadHandle {
   public:
    AheadHandle() = default;
    AheadHandle(AheadHandle&& other) noexcept;
    AheadHandle& operator=(AheadHandle&& other) noexcept;
    ~AheadHandle();
    void stop() noexcept;
    std::unique_ptr<Ahead> ahead;
  };
  /// read() without the decode-ahead queue.
  bool read_direct(cv::Mat& frame_bgr);
  void open_and_validate(FitMode fit, double aspect_tolerance);
  bool read_raw(cv::Mat& raw);
  /// Video files: the next frame from the decoder; false at the end. Throws InputError at a
  /// damaged frame, a stream shorter than its container says, or a non-monotone timestamp.
  bool decode_next(cv::Mat& decoded);
  /// Video files: throws InputError when the frame just decoded is stamped before the last.
  void check_timestamp(double t_ms);
  void map_to_camera(const cv::Mat& raw, cv::Mat& frame_bgr) const;

  AheadHandle ahead_thread_;  // first: stopped before the members it decodes with move
  Kind kind_ = Kind::video_file;
  std::string name_;
  std::filesystem::path path_;
  std::unique_ptr<StrictVideoDecoder> decoder_;
  std::vector<std::filesystem::path> frame_files_;  // frame folder, natural order
  std::vector<cv::Mat> memory_frames_;
  size_t next_raw_ = 0;         // index of the next raw frame (video file: frames decoded)
  std::vector<cv::Mat> ahead_;  // frames decoded for validation, not yet returned (<= 2)
  size_t ahead_next_ = 0;
  int frames_read_ = 0;
  cv::Size video_size_;
  cv::Size camera_size_;
  cv::Rect crop_;             // region of the raw frame that maps to the camera image
  bool passthrough_ = false;  // raw frames are already camera-sized
  VideoToCamera video_to_camera_;
  std::optional<int> container_frame_count_;
  std::optional<double> fps_;
  std::optional<double> last_timestamp_ms_;
};

}  // namespace gv2r::core
