#pragma once
// A candidate's estimated (monocular) depth video, as the baselines read it: a folder of
// single-channel PNG frames in lexical order (NNNN.png), 16-bit (or 8-bit), one per video
// frame; value * png_scale is the estimated depth, known only up to an unknown per-video affine
// map a d + b (CandidateVideo::mono_depth); 0 = invalid. Frames are read on demand.

#include <filesystem>
#include <opencv2/core.hpp>
#include <vector>

namespace gv2r::exp {

class DepthVideo {
 public:
  /// Lists the frames of `folder` (.png files, lexical order) for a camera of `camera_size`;
  /// `png_scale` (> 0) converts PNG values to estimated-depth units
  /// (baselines.mono_depth_png_scale). Throws core::InputError naming the folder when it does
  /// not exist or holds no PNG.
  DepthVideo(const std::filesystem::path& folder, cv::Size camera_size, double png_scale);

  int frame_count() const { return static_cast<int>(files_.size()); }
  const std::filesystem::path& folder() const { return folder_; }

  /// Frame t as CV_32F estimated depth, value * png_scale (0 = invalid), camera size: a frame of
  /// another size with the camera's aspect ratio (0.5 % tolerance) is resized by nearest neighbour.
  /// Throws core::InputError naming the file when it is unreadable, not single-channel 8/16-bit, or
  /// of another aspect ratio; std::out_of_range for t outside [0, frame_count()).
  cv::Mat frame(int t) const;

 private:
  std::filesystem::path folder_;
  cv::Size camera_size_;
  double png_scale_;
  std::vector<std::filesystem::path> files_;
};

}  // namespace gv2r::exp
