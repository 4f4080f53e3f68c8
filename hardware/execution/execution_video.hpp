#pragma once
// Records the camera frames the executor reads (robot in view) as an mp4.

#include <filesystem>
#include <memory>

#include "hardware/execution/executor.hpp"

namespace cv {
class VideoWriter;
}

namespace gv2r::hw {

class ExecutionVideo final : public ExecutionObserver {
 public:
  /// Opens nothing until the first frame. `fps` = 1 / the executor's measure period.
  ExecutionVideo(std::filesystem::path path, double fps);
  ~ExecutionVideo() override;
  ExecutionVideo(const ExecutionVideo&) = delete;
  ExecutionVideo& operator=(const ExecutionVideo&) = delete;

  /// Throws InputError when the file cannot be opened for writing.
  void on_frame(const RgbdFrame& frame) override;
  int frames() const { return frames_; }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  double fps_;
  std::unique_ptr<cv::VideoWriter> writer_;
  int frames_ = 0;
};

}  // namespace gv2r::hw
