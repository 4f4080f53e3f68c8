#include "hardware/execution/execution_video.hpp"

#include <opencv2/videoio.hpp>

#include "core/common/error.hpp"

namespace gv2r::hw {

ExecutionVideo::ExecutionVideo(std::filesystem::path path, double fps)
    : path_(std::move(path)), fps_(fps) {}

ExecutionVideo::~ExecutionVideo() = default;

void ExecutionVideo::on_frame(const RgbdFrame& frame) {
  if (frame.rgb.empty()) return;
  if (!writer_) {
    if (path_.has_parent_path()) std::filesystem::create_directories(path_.parent_path());
    writer_ = std::make_unique<cv::VideoWriter>(
        path_.string(), cv::VideoWriter::fourcc('m', 'p', '4', 'v'), fps_, frame.rgb.size());
    core::require_input(writer_->isOpened(), path_.string() + ": cannot open an mp4 writer");
  }
  writer_->write(frame.rgb);
  ++frames_;
}

}  // namespace gv2r::hw
