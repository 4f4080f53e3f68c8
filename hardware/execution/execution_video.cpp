#include "hardware/execution/execution_video.hpp"

#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "core/common/error.hpp"
#include "core/common/text_strip.hpp"

namespace gv2r::hw {
namespace {

const cv::Scalar kPredicted(0, 220, 255), kFound(60, 200, 60), kLost(40, 40, 230);

cv::Point pixel(const Eigen::Vector2d& uv) { return {cvRound(uv.x()), cvRound(uv.y())}; }

}  // namespace

void draw_execution_sample(cv::Mat& image, const ExecutionSample& sample) {
  const int r = std::max(3, image.rows / 80);
  for (size_t k = 0; k < sample.predicted_uv.size(); ++k) {
    const cv::Point predicted = pixel(sample.predicted_uv[k]);
    const bool searched = k < sample.found_uv.size();
    if (searched && sample.found_uv[k]) {
      const cv::Point found = pixel(*sample.found_uv[k]);
      cv::line(image, predicted, found, kFound, 1, cv::LINE_AA);
      cv::circle(image, found, r, cv::Scalar(0, 0, 0), 3, cv::LINE_AA);
      cv::circle(image, found, r, kFound, 1, cv::LINE_AA);
    }
    const cv::Scalar colour = searched && !sample.found_uv[k] ? kLost : kPredicted;
    cv::drawMarker(image, predicted, colour, cv::MARKER_CROSS, 2 * r, 1, cv::LINE_AA);
  }
  char text[160];
  if (sample.measured)
    std::snprintf(text, sizeof(text), "t %.1f s  e_d %+.1f mm  correction %+.1f mm  %d anchors",
                  sample.t_s, 1000.0 * sample.depth_error_m, 1000.0 * sample.correction_m,
                  sample.anchors_used);
  else
    std::snprintf(text, sizeof(text), "t %.1f s  not measured  correction %+.1f mm", sample.t_s,
                  1000.0 * sample.correction_m);
  core::draw_text_strip(image, text, std::max(14, image.rows / 24) / 30.0);
}

ExecutionVideo::ExecutionVideo(std::filesystem::path path, double fps)
    : path_(std::move(path)), fps_(fps) {}

ExecutionVideo::~ExecutionVideo() {
  try {
    flush();
  } catch (...) {  // a destructor must not throw; frames() then says what was written
  }
}

void ExecutionVideo::on_frame(const RgbdFrame& frame) {
  if (frame.rgb.empty()) return;
  flush();
  if (!writer_) {
    if (path_.has_parent_path()) std::filesystem::create_directories(path_.parent_path());
    writer_ = std::make_unique<cv::VideoWriter>(
        path_.string(), cv::VideoWriter::fourcc('m', 'p', '4', 'v'), fps_, frame.rgb.size());
    core::require_input(writer_->isOpened(), path_.string() + ": cannot open an mp4 writer");
  }
  pending_ = frame.rgb.clone();
}

void ExecutionVideo::on_sample(const ExecutionSample& sample) {
  if (!pending_.empty()) draw_execution_sample(pending_, sample);
}

void ExecutionVideo::flush() {
  if (pending_.empty() || !writer_) return;
  writer_->write(pending_);
  pending_.release();
  ++frames_;
}

}  // namespace gv2r::hw
