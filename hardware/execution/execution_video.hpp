#pragma once
// Records the camera frames the executor reads (robot in view) as an mp4. A frame of the
// follow phase shows what the depth measurement saw in it: each held anchor where the nominal
// motion predicts it (yellow cross) and where the relocalizer found it (green circle, joined to
// the prediction; red cross: not found), and the measured depth error e_d and correction.

#include <filesystem>
#include <memory>
#include <opencv2/core.hpp>

#include "hardware/execution/executor.hpp"

namespace cv {
class VideoWriter;
}

namespace gv2r::hw {

class ExecutionVideo final : public ExecutionObserver {
 public:
  /// Opens nothing until the first frame. `fps` = 1 / the executor's measure period.
  ExecutionVideo(std::filesystem::path path, double fps);
  /// Writes the last frame.
  ~ExecutionVideo() override;
  ExecutionVideo(const ExecutionVideo&) = delete;
  ExecutionVideo& operator=(const ExecutionVideo&) = delete;

  /// Throws InputError when the file cannot be opened for writing.
  void on_frame(const RgbdFrame& frame) override;
  /// Draws the measurement on the frame it was made in (the last one read).
  void on_sample(const ExecutionSample& sample) override;
  /// Writes the frame held back for its measurement; frames() counts it from then on.
  void flush();
  int frames() const { return frames_; }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  double fps_;
  std::unique_ptr<cv::VideoWriter> writer_;
  cv::Mat pending_;  // the last frame read, written when the next one arrives (or at flush)
  int frames_ = 0;
};

/// Draws one follow-phase measurement on `image` (BGR) as ExecutionVideo does.
void draw_execution_sample(cv::Mat& image, const ExecutionSample& sample);

}  // namespace gv2r::hw
