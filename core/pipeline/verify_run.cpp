#include "core/pipeline/verify_run.hpp"

#include <chrono>
#include <future>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "core/anchors/anchor_overlay.hpp"
#include "core/anchors/anchor_sampler.hpp"
#include "core/anchors/local_depth.hpp"
#include "core/common/error.hpp"
#include "core/common/log.hpp"
#include "core/common/stage_log.hpp"
#include "core/common/stopwatch.hpp"
#include "core/common/text_strip.hpp"
#include "core/io/json_file.hpp"
#include "core/tracking/lk_anchor_usability.hpp"
#include "core/tracking/track_candidate.hpp"
#include "core/verify/motion_smoothing.hpp"
#include "core/verify/rigid_verifier.hpp"
#include "core/verify/selection_explanation.hpp"
#include "core/verify/support_check.hpp"

namespace gv2r::core {
namespace fs = std::filesystem;

namespace {

// A candidate frame as the overlay video keeps it: at `scale` of its size (a fresh buffer).
cv::Mat overlay_copy(const cv::Mat& frame, double scale) {
  cv::Mat copy;
  if (scale == 1.0)
    frame.copyTo(copy);
  else
    cv::resize(frame, copy, cv::Size(), scale, scale, cv::INTER_AREA);
  return copy;
}

// Draws on one overlay frame (overlay_copy at `scale`): tracked anchors (green: visible, grey:
// dropped) against the anchors reprojected by the frame's recovered pose (red crosses), with
// the frame's verdict.
void draw_overlay_frame(cv::Mat& canvas, double scale, size_t t, const AnchorSet& anchors,
                        const Tracks& tracks, const CandidateResult& candidate, const Intrinsics& K,
                        double min_confidence) {
  const auto pixel = [scale](const Eigen::Vector2d& uv) {
    return cv::Point(cvRound((uv.x() + 0.5) * scale - 0.5), cvRound((uv.y() + 0.5) * scale - 0.5));
  };
  // Every marker over a black copy of itself (drawn first), so that it shows on any texture.
  const int radius = std::max(3, cvRound(4 * scale));
  const FrameEstimate& estimate = candidate.frames[t];
  for (const bool outline : {true, false}) {
    const int thickness = outline ? 3 : 1;
    for (int k = 0; k < tracks.anchors; ++k) {
      const bool visible = tracks.alpha(static_cast<int>(t), k) >= min_confidence;
      const cv::Scalar ring = visible ? cv::Scalar(0, 230, 0) : cv::Scalar(170, 170, 170);
      cv::circle(canvas, pixel(tracks.at(static_cast<int>(t), k)), radius,
                 outline ? cv::Scalar(0, 0, 0) : ring, thickness, cv::LINE_AA);
      if (!estimate.valid) continue;
      const Eigen::Vector3d p = estimate.dT_camera * anchors[static_cast<size_t>(k)].p_camera;
      if (p.z() <= 0) continue;
      cv::drawMarker(canvas, pixel(K.project(p)),
                     outline ? cv::Scalar(0, 0, 0) : cv::Scalar(40, 40, 255), cv::MARKER_CROSS,
                     2 * radius + 2, thickness, cv::LINE_AA);
    }
  }
  char label[160];
  if (estimate.valid)
    std::snprintf(label, sizeof(label), "%s t=%zu valid inliers=%d e=%.2fpx",
                  candidate.name.c_str(), t, estimate.inliers, estimate.reprojection_error_px);
  else
    std::snprintf(label, sizeof(label), "%s t=%zu INVALID: %s", candidate.name.c_str(), t,
                  estimate.invalid_reason.c_str());
  // White (valid) or red (invalid) text.
  draw_text_strip(canvas, label, std::max(0.3, 0.5 * scale),
                  estimate.valid ? cv::Scalar(255, 255, 255) : cv::Scalar(80, 80, 255));
}

// `frames`: the candidate's frames as overlay_copy made them at `scale`; drawn on in place.
void write_overlay_video(const fs::path& path, std::vector<cv::Mat>& frames, double scale,
                         const AnchorSet& anchors, const Tracks& tracks,
                         const CandidateResult& candidate, const Intrinsics& K,
                         double min_confidence, double fps) {
  if (frames.empty()) return;
  cv::VideoWriter writer(path.string(), cv::VideoWriter::fourcc('m', 'p', '4', 'v'), fps,
                         frames.front().size());
  require_input(writer.isOpened(), path.string() + ": cannot open an mp4 writer");
  for (size_t t = 0; t < frames.size() && t < candidate.frames.size(); ++t) {
    draw_overlay_frame(frames[t], scale, t, anchors, tracks, candidate, K, min_confidence);
    writer.write(frames[t]);
  }
}

// "40 frames, 18 of 20 anchors visible at the end".
std::string tracks_summary(const Tracks& tracks, double min_confidence) {
  int visible = 0;
  const int last = tracks.frames - 1;
  for (int k = 0; last >= 0 && k < tracks.anchors; ++k)
    visible += tracks.alpha(last, k) >= min_confidence ? 1 : 0;
  return std::to_string(tracks.frames) + " frames, " + std::to_string(visible) + " of " +
         std::to_string(tracks.anchors) + " anchors visible at the end";
}

// Waits for an overlay video being written (rethrowing its error) and books its time.
void finish(std::future<double>& overlay, VerifyTimings& timings) {
  if (overlay.valid()) timings.overlay_s += overlay.get();
}

// The support check of an accepted candidate (support_check.hpp): a violation rejects it.
void reject_if_implausible(CandidateResult& candidate, const SupportCheck& support,
                           const VerifyParams& params) {
  if (!candidate.accepted || !params.filter) return;
  const auto violation = support.violation(candidate, params.max_support_penetration_mm / 1000.0);
  if (!violation) return;
  candidate.accepted = false;
  candidate.reject_reason = *violation;
}

}  // namespace

namespace {

// One verify run (verify_run.hpp), step by step: anchors, then per candidate tracking,
// verification and its overlay video, then the selection.
class VerifyBatch {
 public:
  VerifyBatch(const SceneBundle& scene, const Config& config, const VerifyRunOptions& options)
      : scene_(scene),
        config_(config),
        options_(options),
        tracking_params_(TrackingParams::from_config(config)),
        verify_params_(VerifyParams::from_config(config)),
        object_mask_(scene.object_mask()),
        write_(!options.out_dir.empty()) {
    if (!options.tracks_dir.empty()) {
      tracking_params_.tracker = TrackerKind::external;
      tracking_params_.external_tracks_dir = options.tracks_dir;
    }
  }

  VerifyRun run(size_t count, const VideoOpener& open) {
    const auto start = std::chrono::steady_clock::now();
    sample_anchors_and_write_inputs();
    if (verify_params_.support_check) support_ = SupportCheck::from_scene(scene_, object_mask_);
    for (size_t i = 0; i < count; ++i) verify_one(i, count, open);
    finish(pending_overlay_, run_.timings);
    select();
    run_.timings.total_s = seconds_since(start);
    if (write_) write_json_file(options_.out_dir / "result.json", to_json(run_.result));
    return std::move(run_);
  }

 private:
  void sample_anchors_and_write_inputs() {
    const auto t0 = std::chrono::steady_clock::now();
    StageLog anchors_stage("anchors");
    // Only anchors the tracker can follow: its rule, on the mask its templates are restricted to.
    run_.result.anchors =
        sample_anchors(scene_, AnchorParams::from_config(config_),
                       tracker_anchor_usability(scene_.rgb, tracking_params_, object_mask_));
    // What the lk tracker's windows see in depth, for the pose uncertainty (pose_uncertainty.hpp);
    // other trackers' points are not known to be window alignments.
    if (tracking_params_.tracker == TrackerKind::lk)
      for (Anchor& a : run_.result.anchors)
        a.depth_spread_m = window_depth_spread(
            scene_.depth_m, object_mask_, static_cast<int>(std::lround(a.uv.x())),
            static_cast<int>(std::lround(a.uv.y())), tracking_params_.window_px, a.p_camera.z());
    run_.timings.anchors_s = seconds_since(t0);
    anchors_stage.done(std::to_string(run_.result.anchors.size()) + " anchors on " +
                       std::to_string(scene_.parts.size()) + " parts");
    if (!write_) return;
    fs::create_directories(options_.out_dir);
    write_anchors_json(options_.out_dir / "anchors.json", run_.result.anchors);
    cv::imwrite((options_.out_dir / "anchors_overlay.png").string(),
                draw_anchor_overlay(scene_.rgb, run_.result.anchors));
    config_.write_resolved(options_.out_dir);
    if (options_.write_overlays) fs::create_directories(options_.out_dir / "overlays");
  }

  // Candidate i of count: tracked, verified, its overlay video queued.
  void verify_one(size_t i, size_t count, const VideoOpener& open) {
    auto t0 = std::chrono::steady_clock::now();
    set_current_stage("tracking");  // opening decodes the video: bad input is found here
    VideoSource video = open(i);
    const bool keep_frames = write_ && options_.write_overlays;
    // Decoding runs beside the tracking, on the second core; while overlay videos are written
    // that core encodes them, and a third busy thread made the whole run slower (bench/
    // verify_bench: 400 vs 459 ms without overlays, 880 vs 767 ms with them).
    if (!keep_frames) video.decode_ahead();
    std::string of = "(";  // (not "(" + ...: GCC 12 warns falsely, -Wrestrict)
    of += std::to_string(i + 1) + "/" + std::to_string(count) + ")";
    StageLog tracking_stage("tracking", video.name() + " " + of);
    std::vector<cv::Mat> frames;  // kept only for the overlay video, at its scale
    const int frame_total = video.frame_count().value_or(0);
    const std::string progress_label = "tracking " + video.name();
    const FrameCallback on_frame = [&](int t, const cv::Mat& frame) {
      if (keep_frames) frames.push_back(overlay_copy(frame, verify_params_.overlay_scale));
      log_progress(progress_label, t + 1, frame_total);
    };
    const Tracks tracks = track_candidate(scene_.rgb, run_.result.anchors, video, tracking_params_,
                                          on_frame, object_mask_);
    run_.timings.tracking_s += seconds_since(t0);
    tracking_stage.done(tracks_summary(tracks, verify_params_.min_confidence));

    t0 = std::chrono::steady_clock::now();
    StageLog verify_stage("verification", video.name() + " " + of);
    run_.result.candidates.push_back(verify_candidate(video.name(), run_.result.anchors, tracks,
                                                      scene_.intrinsics, verify_params_));
    if (support_) reject_if_implausible(run_.result.candidates.back(), *support_, verify_params_);
    run_.timings.pnp_s += seconds_since(t0);
    const CandidateResult& verified = run_.result.candidates.back();
    if (log_enabled(LogLevel::detail))
      for (const FrameEstimate& f : verified.frames) log_detail(frame_detail(verified.name, f));
    verify_stage.done(candidate_verdict(verified));
    if (!frames.empty())
      queue_overlay(video.name(), std::move(frames), tracks, video.fps().value_or(30.0));
  }

  // Drawn and encoded beside the next candidate's decoding and tracking (one at a time, so at
  // most two candidates' frames are held).
  void queue_overlay(const std::string& name, std::vector<cv::Mat> frames, const Tracks& tracks,
                     double fps) {
    finish(pending_overlay_, run_.timings);
    pending_overlay_ = std::async(
        std::launch::async,
        [path = options_.out_dir / "overlays" / (name + ".mp4"), frames = std::move(frames),
         anchors = run_.result.anchors, tracks, candidate = run_.result.candidates.back(),
         K = scene_.intrinsics, min_confidence = verify_params_.min_confidence,
         scale = verify_params_.overlay_scale, fps]() mutable {
          const auto start = std::chrono::steady_clock::now();
          write_overlay_video(path, frames, scale, anchors, tracks, candidate, K, min_confidence,
                              fps);
          return seconds_since(start);
        });
  }

  void select() {
    const auto t0 = std::chrono::steady_clock::now();
    StageLog selection_stage("selection");
    const int selected = select_candidate(run_.result.candidates, verify_params_);
    if (selected >= 0) {
      const CandidateResult& chosen = run_.result.candidates[static_cast<size_t>(selected)];
      run_.result.selected = chosen.name;
      run_.result.motion = selected_motion(
          chosen, scene_.T_base_camera, verify_params_.smooth_window, verify_params_.smooth_order);
    }
    run_.timings.pnp_s += seconds_since(t0);
    selection_stage.done(
        selection_explanation(run_.result.candidates, run_.result.selected, verify_params_));
  }

  const SceneBundle& scene_;
  const Config& config_;
  const VerifyRunOptions& options_;
  TrackingParams tracking_params_;
  const VerifyParams verify_params_;
  const cv::Mat object_mask_;
  const bool write_;
  std::optional<SupportCheck> support_;
  std::future<double> pending_overlay_;
  VerifyRun run_;
};

}  // namespace

VerifyRun run_verify(const SceneBundle& scene, size_t count, const VideoOpener& open,
                     const Config& config, const VerifyRunOptions& options) {
  return VerifyBatch(scene, config, options).run(count, open);
}

VerifyRun run_verify(const SceneBundle& scene, const fs::path& candidates_dir, const Config& config,
                     const VerifyRunOptions& options) {
  const auto candidates = list_candidates(candidates_dir);
  const TrackingParams tracking_params = TrackingParams::from_config(config);
  const cv::Size camera_size(scene.rgb.cols, scene.rgb.rows);
  return run_verify(
      scene, candidates.size(),
      [&](size_t i) {
        return VideoSource(candidates[i], camera_size, tracking_params.fit_mode,
                           tracking_params.aspect_tolerance);
      },
      config, options);
}

}  // namespace gv2r::core
