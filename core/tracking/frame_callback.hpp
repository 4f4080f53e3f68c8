#pragma once
// A hook the trackers call once per decoded candidate frame, so that a caller that also needs
// the frames (overlay video, a viewer) gets them from the single decoding pass.

#include <functional>
#include <opencv2/core.hpp>

namespace gv2r::core {

/// Called with the frame index t (0-based, = video frame t) and the frame (CV_8UC3 BGR,
/// camera size) after the anchors were tracked into it. The frame buffer stays valid after
/// the call (each frame has its own buffer), so it may be kept.
using FrameCallback = std::function<void(int t, const cv::Mat& frame_bgr)>;

}  // namespace gv2r::core
