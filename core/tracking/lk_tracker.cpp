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
#include "core/tracking/pyramid_lk.hpp"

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
// Pixels the object mask loses at its outline before it becomes the templates' support.
constexpr int kMaskErosionPx = 2;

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
  const int K = static_cast<int>(anchors.size());
  const cv::Size size = first_frame_bgr.size();
  const PyramidLkOptions lk_options{params.window_px, params.pyramid_levels, params.max_iterations,
                                    params.epsilon_px};
  const TemplateAlignOptions align_options{params.max_iterations, params.epsilon_px, 0.5};
  const int reacquire_level = std::min(1, params.pyramid_levels);
  TemplateAlignOptions search_options = align_options;
  search_options.max_iterations = std::min(params.max_iterations, kSearchIterations);

  // Pixels at the mask's outline mix object and background (and a segmentation's outline is
  // uncertain by a pixel or two): the templates keep the object's interior only.
  cv::Mat support;
  if (!object_mask.empty()) cv::erode(object_mask, support, cv::Mat(), {-1, -1}, kMaskErosionPx);
  FramePyramid reference;
  reference.build(first_frame_bgr, params.window_px, params.pyramid_levels);
  std::vector<AnchorTemplate> templates;
  templates.reserve(static_cast<size_t>(K));
  std::vector<AnchorState> states(static_cast<size_t>(K));
  for (int k = 0; k < K; ++k) {
    templates.emplace_back(reference, anchors[static_cast<size_t>(k)].uv, params.window_px,
                           params.min_texture, support);
    AnchorState& s = states[static_cast<size_t>(k)];
    s.warp.b = anchors[static_cast<size_t>(k)].uv;
    s.usable = templates.back().textured() && inside_image(s.warp.b, size);
    s.lost = !s.usable;
  }

  // Working buffers, sized once.
  FramePyramid pyramids[2];
  FramePyramid reference_matched;
  const FramePyramid* prev = &reference;
  int current = 0;
  LkWindow window;  // scratch, rebuilt per use without allocating
  std::vector<unsigned char> good_now(static_cast<size_t>(K)), was_lost(static_cast<size_t>(K));
  std::vector<Eigen::Vector2d> neighbour_src, neighbour_dst;
  std::vector<std::pair<double, int>> by_distance;
  AnchorTemplate::Workspace workspace;
  auto point_of = [](const Eigen::Vector2d& uv) {
    return cv::Point2f(static_cast<float>(uv.x()), static_cast<float>(uv.y()));
  };

  std::vector<Eigen::Vector2d> all_uv;
  std::vector<double> all_alpha;
  if (diagnostics) *diagnostics = LkDiagnostics{};
  if (const auto count = video.frame_count()) {
    all_uv.reserve(static_cast<size_t>(*count) * K);
    all_alpha.reserve(static_cast<size_t>(*count) * K);
    if (diagnostics) {
      diagnostics->fb_error_px.reserve(static_cast<size_t>(*count) * K);
      diagnostics->template_ncc.reserve(static_cast<size_t>(*count) * K);
      diagnostics->reacquired.reserve(static_cast<size_t>(*count) * K);
    }
  }

  cv::Mat frame;
  int t = 0;
  for (; video.read(frame); ++t) {
    FramePyramid& cur = pyramids[current];
    cur.build(frame, params.window_px, params.pyramid_levels);
    if (t == 0) {
      // A generated video is often brighter or darker than the real frame; the translation LK
      // between I0 and frame 0 (not the templates, which compensate themselves) sees I0 with
      // frame 0's global gray level mean and contrast.
      if (match_brightness(reference, cur, params, reference_matched)) prev = &reference_matched;
    }
    const size_t row = all_uv.size();
    all_uv.resize(row + static_cast<size_t>(K), Eigen::Vector2d::Zero());
    all_alpha.resize(row + static_cast<size_t>(K), 0.0);
    if (diagnostics) {
      diagnostics->fb_error_px.resize(row + K, std::numeric_limits<float>::infinity());
      diagnostics->template_ncc.resize(row + K, -1.0f);
      diagnostics->reacquired.resize(row + K, 0);
    }

    for (int k = 0; k < K; ++k) {
      was_lost[static_cast<size_t>(k)] = states[static_cast<size_t>(k)].lost;
      good_now[static_cast<size_t>(k)] = 0;
    }
    for (int k = 0; k < K; ++k) {
      AnchorState& s = states[static_cast<size_t>(k)];
      if (s.lost) continue;
      s.lost = true;          // until accepted below
      s.failed_searches = 0;  // a loss in this frame is searched for from the next one on
      s.next_search = 0;
      const AnchorTemplate& anchor_template = templates[static_cast<size_t>(k)];
      const Eigen::Vector2d previous = s.warp.b;
      // 2-3. Refines a start against the I0 template, then checks forward-backward: LK of the
      // refined position back into the previous frame, from zero motion, through as many
      // levels as the step from there needs. Accepts when alpha reaches min_confidence (and,
      // when `full_match`, the template matches fully).
      auto refine_and_check = [&](const AnchorTemplate& against, AffineWarp warp, bool full_match) {
        const TemplateAlignResult result = against.align(cur, warp, 0, align_options, workspace);
        if (diagnostics) diagnostics->template_ncc[row + k] = static_cast<float>(result.ncc);
        if (!result.converged || !inside_image(warp.b, size)) return false;
        if (full_match && result.ncc < params.full_template_ncc) return false;
        PyramidLkOptions back_options = lk_options;
        back_options.max_level =
            levels_for((warp.b - previous).norm() + 2.0, params.window_px, params.pyramid_levels);
        window.build(cur, point_of(warp.b), back_options);
        cv::Point2f back;
        const double fb_error = window.track_into(*prev, window.uv(), back, back_options)
                                    ? (Eigen::Vector2d(back.x, back.y) - previous).norm()
                                    : std::numeric_limits<double>::infinity();
        if (diagnostics) diagnostics->fb_error_px[row + k] = static_cast<float>(fb_error);
        const double alpha_fb =
            std::isfinite(fb_error) ? ramp(fb_error, params.fb_max_error_px, 0.0) : 0.0;
        const double alpha_ncc =
            ramp(result.ncc, params.min_template_ncc, params.full_template_ncc);
        // A translation-only window cannot follow a patch turning fast, so with
        // trust_full_matches a full affine template match stands on its own.
        const bool trusted = params.trust_full_matches && result.ncc >= params.full_template_ncc;
        const double alpha = trusted ? alpha_ncc : std::min(alpha_fb, alpha_ncc);
        if (alpha < params.min_confidence) return false;
        // (The step from I0 into frame 0 is an offset between two images, not a motion.)
        s.velocity = t == 0 ? Eigen::Vector2d::Zero() : Eigen::Vector2d(warp.b - previous);
        s.turn = params.predict_turn && t > 0 && s.has_velocity
                     ? linear_step(s.warp.A, warp.A, align_options)
                     : Eigen::Matrix2d::Identity();
        s.has_velocity = true;
        s.warp = warp;
        s.lost = false;
        good_now[static_cast<size_t>(k)] = 1;
        all_uv[row + k] = s.warp.b;
        all_alpha[row + k] = alpha;
        if (params.template_update)
          s.recent = anchor_template.resampled(cur, s.warp, params.min_texture);
        return true;
      };
      // 1. Start from the anchor's own constant-velocity prediction when it has one and the
      // template matches there fully; otherwise (and at frame 0, from I0) from the chained
      // pyramidal LK step out of the previous frame.
      const Eigen::Matrix2d A_start = s.turn * s.warp.A;  // turn = I without predict_turn
      if (s.has_velocity &&
          refine_and_check(anchor_template, {A_start, previous + s.velocity}, true))
        continue;
      window.build(*prev, point_of(previous), lk_options);
      cv::Point2f predicted;
      const bool stepped = window.track_into(cur, window.uv(), predicted, lk_options);
      const Eigen::Vector2d stepped_to(predicted.x, predicted.y);
      if (stepped && refine_and_check(anchor_template, {A_start, stepped_to}, false)) continue;
      // Then, with template_update, the same two starts against the anchor's look in the last
      // frame it was tracked into (full matches only).
      if (!s.recent || !s.recent->textured()) continue;
      if (s.has_velocity && refine_and_check(*s.recent, {A_start, previous + s.velocity}, true))
        continue;
      if (stepped) refine_and_check(*s.recent, {A_start, stepped_to}, true);
    }

    // 4. Re-acquisition of anchors lost before this frame, against their I0 templates.
    for (int k = 0; k < K; ++k) {
      AnchorState& s = states[static_cast<size_t>(k)];
      if (!s.usable || !was_lost[static_cast<size_t>(k)] || t < s.next_search) continue;
      // Unless found below, the next attempt waits (the first one after a loss is immediate).
      s.failed_searches = std::min(s.failed_searches + 1, 30);
      s.next_search = t + std::min(1 << std::min(s.failed_searches - 1, 30), kMaxSearchInterval);
      const Eigen::Vector2d& uv0 = anchors[static_cast<size_t>(k)].uv;
      by_distance.clear();
      for (int j = 0; j < K; ++j)
        if (good_now[static_cast<size_t>(j)])
          by_distance.emplace_back((anchors[static_cast<size_t>(j)].uv - uv0).squaredNorm(), j);
      AffineWarp warp = s.warp;  // no neighbours: where it was last seen
      if (by_distance.size() >= 2) {
        const size_t m =
            std::min(by_distance.size(), static_cast<size_t>(params.reacquire_neighbours));
        std::partial_sort(by_distance.begin(), by_distance.begin() + static_cast<long>(m),
                          by_distance.end());
        neighbour_src.clear();
        neighbour_dst.clear();
        for (size_t i = 0; i < m; ++i) {
          const int j = by_distance[i].second;
          neighbour_src.push_back(anchors[static_cast<size_t>(j)].uv);
          neighbour_dst.push_back(states[static_cast<size_t>(j)].warp.b);
        }
        warp = similarity_prediction(neighbour_src, neighbour_dst, uv0);
      }
      if (!inside_image(warp.b, size)) continue;
      const TemplateAlignResult result = templates[static_cast<size_t>(k)].align(
          cur, warp, reacquire_level, search_options, workspace);
      if (!result.converged || !inside_image(warp.b, size)) continue;
      if (diagnostics) diagnostics->template_ncc[row + k] = static_cast<float>(result.ncc);
      const double alpha_ncc = ramp(result.ncc, params.min_template_ncc, params.full_template_ncc);
      if (alpha_ncc < 1.0 || alpha_ncc < params.min_confidence) continue;
      s.warp = warp;
      s.lost = false;
      s.has_velocity = false;
      s.velocity.setZero();
      s.turn.setIdentity();
      if (params.template_update)
        s.recent = templates[static_cast<size_t>(k)].resampled(cur, s.warp, params.min_texture);
      s.failed_searches = 0;
      s.next_search = 0;
      all_uv[row + k] = s.warp.b;
      all_alpha[row + k] = alpha_ncc;
      if (diagnostics) diagnostics->reacquired[row + k] = 1;
    }

    for (int k = 0; k < K; ++k) {
      const AnchorState& s = states[static_cast<size_t>(k)];
      // A lost anchor keeps its last known position; alpha 0 says it is not seen.
      if (s.lost) all_uv[row + k] = s.warp.b;
    }
    if (on_frame) on_frame(t, frame);
    prev = &cur;
    current = 1 - current;
  }

  Tracks tracks(t, K);
  tracks.uv = std::move(all_uv);
  tracks.confidence = std::move(all_alpha);
  return tracks;
}

}  // namespace gv2r::core
