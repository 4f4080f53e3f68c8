#include "core/tracking/lk_tracker.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <stdexcept>

#include "core/tracking/anchor_template.hpp"
#include "core/tracking/frame_pyramid.hpp"
#include "core/tracking/lk_anchor_usability.hpp"
#include "core/tracking/pyramid_lk.hpp"
#include "core/tracking/template_support.hpp"

namespace gv2r::core {
namespace {

struct AnchorState {
  AffineWarp warp;                                     // last accepted warp (I0 template -> frame)
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  // px per frame, when has_velocity
  Eigen::Matrix2d turn = Eigen::Matrix2d::Identity();  // A_t A_{t-1}^-1 (predict_turn)
  std::optional<AnchorTemplate> recent;  // its look in the last tracked frame (template_update)
  bool has_velocity = false;             // tracked into the previous frame by steps 1-3
  bool lost = false;                     // not tracked into the previous frame
  bool usable = false;                   // its template can be localised at all
  int failed_searches = 0;               // re-acquisition attempts that failed since it was lost
  int next_search = 0;                   // frame of the next re-acquisition attempt
};

// Re-acquisition attempts of a lost anchor back off (every frame, then every 2nd, then every
// 4th frame) so that a long occlusion costs little; iterations per level are capped, since a
// search that has not settled by then has not found the anchor.
constexpr int kMaxSearchInterval = 4;
constexpr int kSearchIterations = 10;

// The translation-only backward check is trusted up to this error (pixels); beyond it, the
// affine backward check of forward_backward_error decides.
constexpr double kAffineBackCheckPx = 0.5;

bool inside_image(const Eigen::Vector2d& uv, cv::Size size) {
  return uv.x() >= 0 && uv.y() >= 0 && uv.x() <= size.width - 1.0 && uv.y() <= size.height - 1.0;
}

// Coarsest pyramid level a zero-motion LK search needs to bridge `displacement_px`: the
// window's half radius per level is well inside LK's basin of convergence.
int levels_for(double displacement_px, int window_px, int max_level) {
  const double basin_px = 0.5 * (window_px / 2);
  int level = 0;
  while (level < max_level && displacement_px > basin_px * (1 << level)) ++level;
  return level;
}

double ramp(double value, double zero_at, double one_at) {
  return std::clamp((value - zero_at) / (one_at - zero_at), 0.0, 1.0);
}

// Least-squares 2D similarity dst ~ S * (src - src_mean) + dst_mean over the given pairs.
AffineWarp similarity_prediction(const std::vector<Eigen::Vector2d>& src,
                                 const std::vector<Eigen::Vector2d>& dst,
                                 const Eigen::Vector2d& src_point) {
  Eigen::Vector2d src_mean = Eigen::Vector2d::Zero(), dst_mean = Eigen::Vector2d::Zero();
  for (size_t i = 0; i < src.size(); ++i) src_mean += src[i], dst_mean += dst[i];
  src_mean /= static_cast<double>(src.size());
  dst_mean /= static_cast<double>(src.size());
  double dot = 0, cross = 0, norm = 0;
  for (size_t i = 0; i < src.size(); ++i) {
    const Eigen::Vector2d s = src[i] - src_mean, d = dst[i] - dst_mean;
    dot += s.dot(d);
    cross += s.x() * d.y() - s.y() * d.x();
    norm += s.squaredNorm();
  }
  AffineWarp warp;
  if (norm > 1e-6) warp.A << dot / norm, -cross / norm, cross / norm, dot / norm;
  warp.b = warp.A * (src_point - src_mean) + dst_mean;
  return warp;
}

// The change A_now A_before^-1 of an anchor's linear part over one frame, or the identity when
// A_before is singular or the change exceeds what one alignment may make (no rate to
// extrapolate then).
Eigen::Matrix2d linear_step(const Eigen::Matrix2d& A_before, const Eigen::Matrix2d& A_now,
                            const TemplateAlignOptions& options) {
  if (std::abs(A_before.determinant()) < 1e-6) return Eigen::Matrix2d::Identity();
  const Eigen::Matrix2d step = A_now * A_before.inverse();
  if ((step - Eigen::Matrix2d::Identity()).norm() > options.max_deformation_change)
    return Eigen::Matrix2d::Identity();
  return step;
}

// Builds `matched` from I0 with the gray mean and standard deviation of `frame`; false (and
// nothing built) when they already agree within 2 %.
bool match_brightness(const FramePyramid& reference, const FramePyramid& frame,
                      const TrackingParams& params, FramePyramid& matched) {
  cv::Scalar mean_ref, std_ref, mean_frame, std_frame;
  cv::meanStdDev(reference.level(0), mean_ref, std_ref);
  cv::meanStdDev(frame.level(0), mean_frame, std_frame);
  if (std_ref[0] < 1e-3) return false;
  const double gain = std_frame[0] / std_ref[0];
  const double offset = mean_frame[0] - gain * mean_ref[0];
  if (std::abs(gain - 1.0) < 0.02 && std::abs(offset) < 0.02 * 255) return false;
  cv::Mat adjusted;
  reference.level(0).convertTo(adjusted, CV_8U, gain, offset);
  matched.build(adjusted, params.window_px, params.pyramid_levels);
  return true;
}

cv::Point2f point_of(const Eigen::Vector2d& uv) {
  return cv::Point2f(static_cast<float>(uv.x()), static_cast<float>(uv.y()));
}

// track_lk, step by step (the numbered steps of lk_tracker.hpp): the per-frame step runs the
// per-anchor steps 1-3 for every anchor tracked into the previous frame, then the
// re-acquisition (step 4) of the anchors lost before, then the visibility bookkeeping of the
// lost ones. Holds the I0 templates, each anchor's state, the tracks and diagnostics so far and
// the working buffers (sized once).
class LkTracker {
 public:
  LkTracker(const cv::Mat& first_frame_bgr, const AnchorSet& anchors, const TrackingParams& params,
            const cv::Mat& object_mask, std::optional<int> frame_count, LkDiagnostics* diagnostics);
  LkTracker(const LkTracker&) = delete;
  LkTracker& operator=(const LkTracker&) = delete;

  /// Tracks every anchor into the next video frame (t = frames()).
  void track_frame(const cv::Mat& frame);
  int frames() const { return t_; }
  /// The tracks of every frame so far; the tracker is spent after this.
  Tracks take_tracks();

 private:
  // Per-frame step.
  void begin_frame_rows();
  // Per-anchor step: 1. start, 2. refinement, 3. confidence.
  void track_anchor(int k);
  bool refine_and_check(int k, const AnchorTemplate& against, AffineWarp warp, bool full_match,
                        const Eigen::Vector2d& previous);
  double forward_backward_error(const AnchorTemplate& anchor_template, const AffineWarp& warp,
                                const Eigen::Vector2d& previous);
  void accept_tracked(int k, const AffineWarp& warp, const Eigen::Vector2d& previous, double alpha);
  // Re-acquisition (step 4) and visibility bookkeeping.
  void reacquire(int k);
  AffineWarp reacquisition_start(int k);
  void keep_lost_positions();
  // Diagnostics of the current frame.
  void note_ncc(int k, double ncc);
  void note_fb_error(int k, double fb_error);

  AnchorState& state(int k) { return states_[static_cast<size_t>(k)]; }
  size_t slot(int k) const { return row_ + static_cast<size_t>(k); }

  const AnchorSet& anchors_;
  const TrackingParams& params_;
  LkDiagnostics* diagnostics_;
  const int K_;
  const cv::Size size_;
  const PyramidLkOptions lk_options_;
  const TemplateAlignOptions align_options_;
  TemplateAlignOptions search_options_;
  const int reacquire_level_;

  FramePyramid reference_;  // I0
  std::vector<AnchorTemplate> templates_;
  std::vector<AnchorState> states_;
  std::vector<Eigen::Vector2d> all_uv_;  // the tracks so far, [t * K + k]
  std::vector<double> all_alpha_;

  // The current frame t: its pyramid, the previous frame's (I0, brightness-matched to frame 0,
  // before frame 0) and the first slot of its row in the tracks.
  FramePyramid pyramids_[2];
  FramePyramid reference_matched_;
  const FramePyramid* prev_ = &reference_;
  const FramePyramid* cur_ = nullptr;
  int current_ = 0;
  int t_ = 0;
  size_t row_ = 0;

  // Working buffers, sized once.
  LkWindow window_;  // rebuilt per use without allocating
  std::vector<unsigned char> good_now_, was_lost_;
  std::vector<Eigen::Vector2d> neighbour_src_, neighbour_dst_;
  std::vector<std::pair<double, int>> by_distance_;
  AnchorTemplate::Workspace workspace_;
};

LkTracker::LkTracker(const cv::Mat& first_frame_bgr, const AnchorSet& anchors,
                     const TrackingParams& params, const cv::Mat& object_mask,
                     std::optional<int> frame_count, LkDiagnostics* diagnostics)
    : anchors_(anchors),
      params_(params),
      diagnostics_(diagnostics),
      K_(static_cast<int>(anchors.size())),
      size_(first_frame_bgr.size()),
      lk_options_{params.window_px, params.pyramid_levels, params.max_iterations,
                  params.epsilon_px},
      align_options_{params.max_iterations, params.epsilon_px, 0.5},
      search_options_(align_options_),
      reacquire_level_(std::min(1, params.pyramid_levels)),
      good_now_(static_cast<size_t>(K_)),
      was_lost_(static_cast<size_t>(K_)) {
  search_options_.max_iterations = std::min(params.max_iterations, kSearchIterations);
  // The templates keep the object's interior only (template_support.hpp).
  const cv::Mat support = lk_template_support(object_mask);
  reference_.build(first_frame_bgr, params.window_px, params.pyramid_levels);
  templates_.reserve(static_cast<size_t>(K_));
  states_.resize(static_cast<size_t>(K_));
  for (int k = 0; k < K_; ++k) {
    templates_.emplace_back(reference_, anchors[static_cast<size_t>(k)].uv, params.window_px,
                            params.min_texture, support);
    AnchorState& s = state(k);
    s.warp.b = anchors[static_cast<size_t>(k)].uv;
    s.usable = lk_template_usable(templates_.back(), size_);
    s.lost = !s.usable;
  }
  if (diagnostics_) *diagnostics_ = LkDiagnostics{};
  if (!frame_count) return;
  const size_t slots = static_cast<size_t>(*frame_count) * K_;
  all_uv_.reserve(slots);
  all_alpha_.reserve(slots);
  if (diagnostics_) {
    diagnostics_->fb_error_px.reserve(slots);
    diagnostics_->template_ncc.reserve(slots);
    diagnostics_->reacquired.reserve(slots);
  }
}

// ---- Per-frame step ----

void LkTracker::track_frame(const cv::Mat& frame) {
  FramePyramid& cur = pyramids_[current_];
  cur.build(frame, params_.window_px, params_.pyramid_levels);
  cur_ = &cur;
  // A generated video is often brighter or darker than the real frame; the translation LK
  // between I0 and frame 0 (not the templates, which compensate themselves) sees I0 with
  // frame 0's global gray level mean and contrast.
  if (t_ == 0 && match_brightness(reference_, cur, params_, reference_matched_))
    prev_ = &reference_matched_;
  begin_frame_rows();
  for (int k = 0; k < K_; ++k) track_anchor(k);
  for (int k = 0; k < K_; ++k) reacquire(k);
  keep_lost_positions();
  prev_ = &cur;
  current_ = 1 - current_;
  ++t_;
}

// Appends frame t's row (lost, no diagnostics) and notes which anchors were lost before it.
void LkTracker::begin_frame_rows() {
  row_ = all_uv_.size();
  const size_t end = row_ + static_cast<size_t>(K_);
  all_uv_.resize(end, Eigen::Vector2d::Zero());
  all_alpha_.resize(end, 0.0);
  if (diagnostics_) {
    diagnostics_->fb_error_px.resize(end, std::numeric_limits<float>::infinity());
    diagnostics_->template_ncc.resize(end, -1.0f);
    diagnostics_->reacquired.resize(end, 0);
  }
  for (int k = 0; k < K_; ++k) {
    was_lost_[static_cast<size_t>(k)] = state(k).lost;
    good_now_[static_cast<size_t>(k)] = 0;
  }
}

Tracks LkTracker::take_tracks() {
  Tracks tracks(t_, K_);
  tracks.uv = std::move(all_uv_);
  tracks.confidence = std::move(all_alpha_);
  return tracks;
}

// ---- Per-anchor step ----

// 1. Start from the anchor's own constant-velocity prediction when it has one and the template
// matches there fully; otherwise (and at frame 0, from I0) from the chained pyramidal LK step
// out of the previous frame. Then, with template_update, the same two starts against the
// anchor's look in the last frame it was tracked into (full matches only).
void LkTracker::track_anchor(int k) {
  AnchorState& s = state(k);
  if (s.lost) return;
  s.lost = true;          // until accepted below
  s.failed_searches = 0;  // a loss in this frame is searched for from the next one on
  s.next_search = 0;
  const AnchorTemplate& anchor_template = templates_[static_cast<size_t>(k)];
  const Eigen::Vector2d previous = s.warp.b;
  const Eigen::Matrix2d A_start = s.turn * s.warp.A;  // turn = I without predict_turn
  if (s.has_velocity &&
      refine_and_check(k, anchor_template, {A_start, previous + s.velocity}, true, previous))
    return;
  window_.build(*prev_, point_of(previous), lk_options_);
  cv::Point2f predicted;
  const bool stepped = window_.track_into(*cur_, window_.uv(), predicted, lk_options_);
  const Eigen::Vector2d stepped_to(predicted.x, predicted.y);
  if (stepped && refine_and_check(k, anchor_template, {A_start, stepped_to}, false, previous))
    return;
  if (!s.recent || !s.recent->textured()) return;
  if (s.has_velocity &&
      refine_and_check(k, *s.recent, {A_start, previous + s.velocity}, true, previous))
    return;
  if (stepped) refine_and_check(k, *s.recent, {A_start, stepped_to}, true, previous);
}

// 2-3. Refines a start against a template, then checks forward-backward. Accepts when alpha
// reaches min_confidence (and, when `full_match`, the template matches fully).
bool LkTracker::refine_and_check(int k, const AnchorTemplate& against, AffineWarp warp,
                                 bool full_match, const Eigen::Vector2d& previous) {
  const TemplateAlignResult result = against.align(*cur_, warp, 0, align_options_, workspace_);
  note_ncc(k, result.ncc);
  if (!result.converged || !inside_image(warp.b, size_)) return false;
  if (full_match && result.ncc < params_.full_template_ncc) return false;
  const double fb_error = forward_backward_error(against, warp, previous);
  note_fb_error(k, fb_error);
  const double alpha_fb =
      std::isfinite(fb_error) ? ramp(fb_error, params_.fb_max_error_px, 0.0) : 0.0;
  const double alpha_ncc = ramp(result.ncc, params_.min_template_ncc, params_.full_template_ncc);
  const double alpha = std::min(alpha_fb, alpha_ncc);
  if (alpha < params_.min_confidence) return false;
  accept_tracked(k, warp, previous, alpha);
  return true;
}

// LK of the refined position back into the previous frame, from zero motion, through as many
// levels as the step from `previous` needs: its distance from `previous` (inf when the step
// fails). A translation-only window lands off a patch that turns between the frames (1-5 px at
// 10 degrees per frame); where it lands more than kAffineBackCheckPx off, the patch's own look in
// this frame is aligned affinely into the previous frame from there, and that alignment, when it
// converges, gives the error. A false forward match stays far off: its look belongs elsewhere.
double LkTracker::forward_backward_error(const AnchorTemplate& anchor_template,
                                         const AffineWarp& warp, const Eigen::Vector2d& previous) {
  PyramidLkOptions back_options = lk_options_;
  back_options.max_level =
      levels_for((warp.b - previous).norm() + 2.0, params_.window_px, params_.pyramid_levels);
  window_.build(*cur_, point_of(warp.b), back_options);
  cv::Point2f back;
  if (!window_.track_into(*prev_, window_.uv(), back, back_options))
    return std::numeric_limits<double>::infinity();
  const Eigen::Vector2d landed(back.x, back.y);
  const double translation_error = (landed - previous).norm();
  if (translation_error <= kAffineBackCheckPx) return translation_error;
  const AnchorTemplate look = anchor_template.resampled(*cur_, warp, params_.min_texture);
  if (!look.textured()) return translation_error;
  AffineWarp back_warp{warp.A, landed};
  const TemplateAlignResult result = look.align(*prev_, back_warp, 0, align_options_, workspace_);
  return result.converged ? (back_warp.b - previous).norm() : translation_error;
}

// The anchor tracked into frame t at `warp` with confidence `alpha`: its motion state (velocity,
// turn rate, recent look) follows.
void LkTracker::accept_tracked(int k, const AffineWarp& warp, const Eigen::Vector2d& previous,
                               double alpha) {
  AnchorState& s = state(k);
  // (The step from I0 into frame 0 is an offset between two images, not a motion.)
  s.velocity = t_ == 0 ? Eigen::Vector2d::Zero() : Eigen::Vector2d(warp.b - previous);
  s.turn = params_.predict_turn && t_ > 0 && s.has_velocity
               ? linear_step(s.warp.A, warp.A, align_options_)
               : Eigen::Matrix2d::Identity();
  s.has_velocity = true;
  s.warp = warp;
  s.lost = false;
  good_now_[static_cast<size_t>(k)] = 1;
  all_uv_[slot(k)] = s.warp.b;
  all_alpha_[slot(k)] = alpha;
  if (params_.template_update)
    s.recent = templates_[static_cast<size_t>(k)].resampled(*cur_, s.warp, params_.min_texture);
}

// ---- Re-acquisition and visibility bookkeeping ----

// 4. An anchor lost before this frame, searched against its I0 template when its back-off
// allows; accepted only at a full match.
void LkTracker::reacquire(int k) {
  AnchorState& s = state(k);
  if (!s.usable || !was_lost_[static_cast<size_t>(k)] || t_ < s.next_search) return;
  // Unless found below, the next attempt waits (the first one after a loss is immediate).
  s.failed_searches = std::min(s.failed_searches + 1, 30);
  s.next_search = t_ + std::min(1 << std::min(s.failed_searches - 1, 30), kMaxSearchInterval);
  AffineWarp warp = reacquisition_start(k);
  if (!inside_image(warp.b, size_)) return;
  const AnchorTemplate& anchor_template = templates_[static_cast<size_t>(k)];
  const TemplateAlignResult result =
      anchor_template.align(*cur_, warp, reacquire_level_, search_options_, workspace_);
  if (!result.converged || !inside_image(warp.b, size_)) return;
  note_ncc(k, result.ncc);
  const double alpha_ncc = ramp(result.ncc, params_.min_template_ncc, params_.full_template_ncc);
  if (alpha_ncc < 1.0 || alpha_ncc < params_.min_confidence) return;
  s.warp = warp;
  s.lost = false;
  s.has_velocity = false;
  s.velocity.setZero();
  s.turn.setIdentity();
  if (params_.template_update)
    s.recent = anchor_template.resampled(*cur_, s.warp, params_.min_texture);
  s.failed_searches = 0;
  s.next_search = 0;
  all_uv_[slot(k)] = s.warp.b;
  all_alpha_[slot(k)] = alpha_ncc;
  if (diagnostics_) diagnostics_->reacquired[slot(k)] = 1;
}

// Where the similarity motion (I0 -> t) of the anchor's nearest neighbours tracked into this
// frame puts it; with fewer than two such neighbours, where it was last seen.
AffineWarp LkTracker::reacquisition_start(int k) {
  const Eigen::Vector2d& uv0 = anchors_[static_cast<size_t>(k)].uv;
  by_distance_.clear();
  for (int j = 0; j < K_; ++j)
    if (good_now_[static_cast<size_t>(j)])
      by_distance_.emplace_back((anchors_[static_cast<size_t>(j)].uv - uv0).squaredNorm(), j);
  if (by_distance_.size() < 2) return state(k).warp;
  const size_t m = std::min(by_distance_.size(), static_cast<size_t>(params_.reacquire_neighbours));
  std::partial_sort(by_distance_.begin(), by_distance_.begin() + static_cast<long>(m),
                    by_distance_.end());
  neighbour_src_.clear();
  neighbour_dst_.clear();
  for (size_t i = 0; i < m; ++i) {
    const int j = by_distance_[i].second;
    neighbour_src_.push_back(anchors_[static_cast<size_t>(j)].uv);
    neighbour_dst_.push_back(state(j).warp.b);
  }
  return similarity_prediction(neighbour_src_, neighbour_dst_, uv0);
}

// A lost anchor keeps its last known position; alpha 0 says it is not seen.
void LkTracker::keep_lost_positions() {
  for (int k = 0; k < K_; ++k)
    if (state(k).lost) all_uv_[slot(k)] = state(k).warp.b;
}

// ---- Diagnostics (of the last attempt made for an anchor in the current frame) ----

void LkTracker::note_ncc(int k, double ncc) {
  if (diagnostics_) diagnostics_->template_ncc[slot(k)] = static_cast<float>(ncc);
}

void LkTracker::note_fb_error(int k, double fb_error) {
  if (diagnostics_) diagnostics_->fb_error_px[slot(k)] = static_cast<float>(fb_error);
}

}  // namespace

Tracks track_lk(const cv::Mat& first_frame_bgr, const AnchorSet& anchors, VideoSource& video,
                const TrackingParams& params, const FrameCallback& on_frame,
                LkDiagnostics* diagnostics, const cv::Mat& object_mask) {
  if (first_frame_bgr.empty() || first_frame_bgr.size() != video.camera_size())
    throw std::invalid_argument("track_lk: first frame must have the camera size of the video");
  if (!object_mask.empty() &&
      (object_mask.size() != first_frame_bgr.size() || object_mask.type() != CV_8UC1))
    throw std::invalid_argument(
        "track_lk: the object mask must be CV_8U of the first frame's size");
  LkTracker tracker(first_frame_bgr, anchors, params, object_mask, video.frame_count(),
                    diagnostics);
  cv::Mat frame;
  while (video.read(frame)) {
    tracker.track_frame(frame);
    if (on_frame) on_frame(tracker.frames() - 1, frame);
  }
  return tracker.take_tracks();
}

}  // namespace gv2r::core
