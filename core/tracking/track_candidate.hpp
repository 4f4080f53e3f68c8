#pragma once
// Phase 2 entry point: the anchors through one candidate video with the configured tracker.

#include <opencv2/core.hpp>

#include "core/anchors/anchor_set.hpp"
#include "core/io/video_source.hpp"
#include "core/tracking/frame_callback.hpp"
#include "core/tracking/tracking_params.hpp"
#include "core/tracking/tracks.hpp"

namespace gv2r::core {

/// Tracks `anchors` (uv in pixels of the real first frame I0 = `first_frame_bgr`, CV_8UC3 of
/// the camera size) through `video` with params.tracker (lk_tracker.hpp, dis_tracker.hpp,
/// external_tracks.hpp). Returns one track per anchor in anchors order, frame t = video frame
/// t, uv in camera pixels of I0's camera, alpha in [0, 1]. Reads the video once to its end
/// (call with a freshly opened source) and calls `on_frame` for every frame. Throws
/// InputError naming the file for bad videos or external track files. `object_mask` (CV_8U of
/// I0's size, e.g. SceneBundle::object_mask()) restricts the lk templates to the object when
/// params.mask_templates is set; the other trackers ignore it.
Tracks track_candidate(const cv::Mat& first_frame_bgr, const AnchorSet& anchors, VideoSource& video,
                       const TrackingParams& params, const FrameCallback& on_frame = {},
                       const cv::Mat& object_mask = cv::Mat());

}  // namespace gv2r::core
