#include "core/tracking/track_candidate.hpp"

#include "core/tracking/dis_tracker.hpp"
#include "core/tracking/external_tracks.hpp"
#include "core/tracking/lk_tracker.hpp"

namespace gv2r::core {

Tracks track_candidate(const cv::Mat& first_frame_bgr, const AnchorSet& anchors, VideoSource& video,
                       const TrackingParams& params, const FrameCallback& on_frame,
                       const cv::Mat& object_mask) {
  switch (params.tracker) {
    case TrackerKind::lk:
      return track_lk(first_frame_bgr, anchors, video, params, on_frame, nullptr,
                      params.mask_templates ? object_mask : cv::Mat());
    case TrackerKind::dis:
      return track_dis(first_frame_bgr, anchors, video, params, on_frame);
    case TrackerKind::external:
      return read_external_tracks(external_track_files(video, params.external_tracks_dir),
                                  static_cast<int>(anchors.size()), video, on_frame);
  }
  return {};
}

}  // namespace gv2r::core
