#include "core/tracking/external_tracks.hpp"

#include <cmath>
#include <string>
#include <vector>

#include "core/common/error.hpp"
#include "core/io/npy.hpp"

namespace gv2r::core {
namespace fs = std::filesystem;
namespace {

std::string shape_text(const std::vector<int64_t>& shape) {
  std::string text = "[";
  for (size_t i = 0; i < shape.size(); ++i) text += (i ? ", " : "") + std::to_string(shape[i]);
  return text + "]";
}

// CoTracker returns a batch of one ([1, T, K, 2] tracks, [1, T, K] visibility): the same
// values in C order as [T, K, 2] / [T, K], so the batch axis is dropped.
std::vector<int64_t> without_batch_of_one(const std::vector<int64_t>& shape, size_t rank) {
  if (shape.size() == rank + 1 && shape[0] == 1) return {shape.begin() + 1, shape.end()};
  return shape;
}

}  // namespace

ExternalTrackFiles external_track_files(const VideoSource& video, const fs::path& dir) {
  const fs::path folder = dir.empty() ? video.path().parent_path() : dir;
  return {folder / (video.name() + ".tracks.npy"), folder / (video.name() + ".visibility.npy")};
}

Tracks read_external_tracks(const ExternalTrackFiles& files, int anchor_count, VideoSource& video,
                            const FrameCallback& on_frame) {
  const std::string tracks_name = files.tracks.string();
  const std::string visibility_name = files.visibility.string();
  const NpyArray tracks_array = read_npy(files.tracks);
  const NpyArray visibility_array = read_npy(files.visibility);

  require_input(tracks_array.dtype == NpyDtype::float32 || tracks_array.dtype == NpyDtype::float64,
                tracks_name + ": dtype " + npy_dtype_name(tracks_array.dtype) +
                    ", expected float32 or float64");
  const std::vector<int64_t> shape = without_batch_of_one(tracks_array.shape, 3);
  const std::string k = std::to_string(anchor_count);
  require_input(shape.size() == 3 && shape[1] == anchor_count && shape[2] == 2,
                tracks_name + ": shape " + shape_text(tracks_array.shape) + ", expected [T, " + k +
                    ", 2] or [1, T, " + k +
                    ", 2] (T frames, one track per anchor of anchors.json, x and y)");
  const int64_t T = shape[0];
  const std::vector<int64_t> expected_visibility{T, anchor_count};
  require_input(without_batch_of_one(visibility_array.shape, 2) == expected_visibility,
                visibility_name + ": shape " + shape_text(visibility_array.shape) + ", expected " +
                    shape_text(expected_visibility) + " or [1, " + std::to_string(T) + ", " + k +
                    "] to match " + files.tracks.filename().string());
  const bool float_visibility =
      visibility_array.dtype == NpyDtype::float32 || visibility_array.dtype == NpyDtype::float64;
  if (float_visibility) {
    for (size_t i = 0; i < visibility_array.values.size(); ++i) {
      const double v = visibility_array.values[i];
      require_input(!(v < -1e-6 || v > 1 + 1e-6),
                    visibility_name + ": value " + std::to_string(v) + " at [" +
                        std::to_string(i / anchor_count) + ", " + std::to_string(i % anchor_count) +
                        "] is outside [0, 1] (save visibility or confidence, not logits)");
    }
  }

  // The exact frame count is known only once the video has been read through.
  cv::Mat frame;
  while (video.read(frame))
    if (on_frame) on_frame(video.frames_read() - 1, frame);
  const int frames = video.frames_read();
  require_input(T == frames, tracks_name + ": shape " + shape_text(shape) + ", expected [" +
                                 std::to_string(frames) + ", " + std::to_string(anchor_count) +
                                 ", 2]: the video " + video.path().string() + " has " +
                                 std::to_string(frames) + " frames");

  Tracks tracks(frames, anchor_count);
  const VideoToCamera& map = video.video_to_camera();
  const cv::Size size = video.camera_size();
  for (int t = 0; t < frames; ++t) {
    for (int k = 0; k < anchor_count; ++k) {
      const size_t i = tracks.index(t, k);
      const Eigen::Vector2d uv_video(tracks_array.values[2 * i], tracks_array.values[2 * i + 1]);
      const double v = visibility_array.values[i];
      double alpha = float_visibility ? std::clamp(v, 0.0, 1.0) : (v != 0 ? 1.0 : 0.0);
      Eigen::Vector2d uv_camera = Eigen::Vector2d::Zero();
      if (uv_video.allFinite()) {
        uv_camera = map.apply(uv_video);
        if (!(uv_camera.x() >= 0 && uv_camera.y() >= 0 && uv_camera.x() <= size.width - 1.0 &&
              uv_camera.y() <= size.height - 1.0))
          alpha = 0.0;
      } else {
        alpha = 0.0;
      }
      tracks.at(t, k) = uv_camera;
      tracks.alpha(t, k) = alpha;
    }
  }
  return tracks;
}

void write_external_tracks(const ExternalTrackFiles& files, const Tracks& tracks) {
  NpyArray uv{{tracks.frames, tracks.anchors, 2}, {}};
  NpyArray visibility{{tracks.frames, tracks.anchors}, tracks.confidence};
  uv.values.reserve(2 * tracks.uv.size());
  for (const Eigen::Vector2d& p : tracks.uv) uv.values.insert(uv.values.end(), {p.x(), p.y()});
  for (const fs::path& file : {files.tracks, files.visibility})
    if (file.has_parent_path()) fs::create_directories(file.parent_path());
  write_npy(files.tracks, uv);
  write_npy(files.visibility, visibility);
}

}  // namespace gv2r::core
