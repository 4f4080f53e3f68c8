#include "core/tracking/dis_tracker.hpp"

#include <algorithm>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <vector>

#include "core/tracking/dense_flow.hpp"

namespace gv2r::core {

Tracks track_dis(const cv::Mat& first_frame_bgr, const AnchorSet& anchors, VideoSource& video,
                 const TrackingParams& params, const FrameCallback& on_frame) {
  if (first_frame_bgr.empty() || first_frame_bgr.size() != video.camera_size())
    throw std::invalid_argument("track_dis: first frame must have the camera size of the video");
  const size_t K = anchors.size();
  const cv::Size size = first_frame_bgr.size();
  auto inside = [&](const Eigen::Vector2d& p) {
    return p.x() >= 0 && p.y() >= 0 && p.x() <= size.width - 1.0 && p.y() <= size.height - 1.0;
  };
  DenseFlow flow_engine(params.dis_preset);
  cv::Mat prev_gray, cur_gray, forward, backward, frame;
  cv::cvtColor(first_frame_bgr, prev_gray, cv::COLOR_BGR2GRAY);
  std::vector<Eigen::Vector2d> position(K);
  std::vector<unsigned char> lost(K, 0);
  for (size_t k = 0; k < K; ++k) {
    position[k] = anchors[k].uv;
    lost[k] = !inside(position[k]);
  }
  std::vector<Eigen::Vector2d> all_uv;
  std::vector<double> all_alpha;
  int t = 0;
  for (; video.read(frame); ++t) {
    cv::cvtColor(frame, cur_gray, cv::COLOR_BGR2GRAY);
    flow_engine.compute(prev_gray, cur_gray, forward);
    flow_engine.compute(cur_gray, prev_gray, backward);
    for (size_t k = 0; k < K; ++k) {
      double alpha = 0.0;
      if (!lost[k]) {
        const Eigen::Vector2d next = position[k] + sample_flow(forward, position[k]);
        if (inside(next)) {
          const double fb_error = (next + sample_flow(backward, next) - position[k]).norm();
          alpha = std::clamp(1.0 - fb_error / params.fb_max_error_px, 0.0, 1.0);
          position[k] = next;
        }
        if (alpha < params.min_confidence) {
          alpha = 0.0;
          lost[k] = 1;
        }
      }
      all_uv.push_back(position[k]);
      all_alpha.push_back(alpha);
    }
    if (on_frame) on_frame(t, frame);
    std::swap(prev_gray, cur_gray);
  }
  Tracks tracks(t, static_cast<int>(K));
  tracks.uv = std::move(all_uv);
  tracks.confidence = std::move(all_alpha);
  return tracks;
}

}  // namespace gv2r::core
