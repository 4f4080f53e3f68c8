#include "experiments/baselines/depth_video.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "core/common/error.hpp"
#include "core/io/video_source.hpp"

namespace gv2r::exp {
namespace fs = std::filesystem;

DepthVideo::DepthVideo(const fs::path& folder, cv::Size camera_size, double png_scale)
    : folder_(folder), camera_size_(camera_size), png_scale_(png_scale) {
  core::require_input(fs::is_directory(folder),
                      folder.string() + ": estimated depth video folder does not exist");
  for (const auto& entry : fs::directory_iterator(folder)) {
    std::string ext = entry.path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
    if (entry.is_regular_file() && ext == ".png") files_.push_back(entry.path());
  }
  std::sort(files_.begin(), files_.end());
  core::require_input(!files_.empty(),
                      folder.string() + ": estimated depth video folder holds no .png frame");
}

cv::Mat DepthVideo::frame(int t) const {
  if (t < 0 || t >= frame_count()) throw std::out_of_range("DepthVideo::frame: index out of range");
  const fs::path& file = files_[static_cast<size_t>(t)];
  const cv::Mat raw = cv::imread(file.string(), cv::IMREAD_UNCHANGED);
  core::require_input(!raw.empty(), file.string() + ": cannot read the depth frame");
  core::require_input(raw.channels() == 1 && (raw.depth() == CV_16U || raw.depth() == CV_8U),
                      file.string() + ": depth frame must be a single-channel 8- or 16-bit PNG");
  cv::Mat values;
  raw.convertTo(values, CV_32F, png_scale_);
  if (values.size() == camera_size_) return values;
  const double aspect_video = static_cast<double>(values.cols) / values.rows;
  const double aspect_camera = static_cast<double>(camera_size_.width) / camera_size_.height;
  core::require_input(
      std::abs(aspect_video / aspect_camera - 1.0) <= core::kDefaultAspectTolerance,
      file.string() + ": depth frame is " + std::to_string(values.cols) + "x" +
          std::to_string(values.rows) + ", another aspect ratio than the camera's " +
          std::to_string(camera_size_.width) + "x" + std::to_string(camera_size_.height));
  cv::Mat resized;
  cv::resize(values, resized, camera_size_, 0, 0, cv::INTER_NEAREST);
  return resized;
}

}  // namespace gv2r::exp
