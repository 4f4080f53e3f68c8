#pragma once
// The second tracker (`tracking.tracker: dis`): OpenCV's dense DIS optical flow, chained frame
// to frame (I0 -> video frame 0 -> 1 -> ...), sampled bilinearly at each anchor. Confidence
// comes from a backward flow: with p_t = p_{t-1} + F(p_{t-1}) and the backward flow B from
// frame t to t-1, e_fb = |p_t + B(p_t) - p_{t-1}| and alpha = clamp(1 - e_fb / fb_max_error_px,
// 0, 1). An anchor whose alpha falls below min_confidence or that leaves the image is lost
// for the rest of the video (alpha 0): a chained point has nothing to be re-found against.
// Chaining accumulates drift; this tracker is a baseline, not the method's default.

#include <opencv2/core.hpp>

#include "core/anchors/anchor_set.hpp"
#include "core/io/video_source.hpp"
#include "core/tracking/frame_callback.hpp"
#include "core/tracking/tracking_params.hpp"
#include "core/tracking/tracks.hpp"

namespace gv2r::core {

/// Same contract as track_lk (lk_tracker.hpp): anchors uv in I0 = `first_frame_bgr` pixels,
/// one track per anchor in anchors order, frame t = video frame t, camera pixels.
Tracks track_dis(const cv::Mat& first_frame_bgr, const AnchorSet& anchors, VideoSource& video,
                 const TrackingParams& params, const FrameCallback& on_frame = {});

}  // namespace gv2r::core
