#include "sim/videogen/imperfections.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/common/error.hpp"
#include "core/common/random.hpp"

namespace gv2r::sim {
namespace {

// Stream labels of the candidate's draws.
constexpr std::uint64_t kWobbleStream = 0x3b0b, kBoilStream = 0xb011, kDrawStream = 0xd4a3;
// Spatial frequencies, cycles per object size: the wobble bends the whole object, boiling
// moves its texture on the scale of its details.
constexpr double kWobbleCyclesMin = 0.5, kWobbleCyclesMax = 1.5;
constexpr double kBoilCyclesMin = 3.0, kBoilCyclesMax = 5.0;
// Correlation of the camera jitter from one frame to the next.
constexpr double kJitterCorrelation = 0.8;

// The strengths the candidate's quality factor scales, by their key in the config and in the
// ground truth.
struct ScaledStrength {
  const char* key;
  double ImperfectionOptions::*field;
};
constexpr ScaledStrength kScaledStrengths[] = {
    {"wobble_px", &ImperfectionOptions::wobble_px},
    {"boil_px", &ImperfectionOptions::boil_px},
    {"flicker", &ImperfectionOptions::flicker},
    {"exposure_drift", &ImperfectionOptions::exposure_drift},
    {"blur_shutter", &ImperfectionOptions::blur_shutter},
    {"jitter_px", &ImperfectionOptions::jitter_px}};

/// 1 inside `mask` (within roi), falling linearly to 0 at `margin` px outside it.
cv::Mat outside_weight(const cv::Mat& mask, double margin) {
  cv::Mat outside, dist;
  cv::bitwise_not(mask, outside);
  cv::distanceTransform(outside, dist, cv::DIST_L2, 3);
  cv::Mat weight = 1.0 - dist / margin;
  return cv::max(weight, 0.0);
}

/// 0 on the outline of `mask`, rising linearly to 1 at `depth` px inside it.
cv::Mat inside_weight(const cv::Mat& mask, double depth) {
  cv::Mat dist;
  cv::distanceTransform(mask, dist, cv::DIST_L2, 3);
  cv::Mat weight = dist / depth;
  return cv::min(weight, 1.0);
}

/// A line kernel of length `length` px along `direction` (unit), normalised.
cv::Mat line_kernel(double length, const cv::Point2d& direction) {
  const int half = static_cast<int>(std::ceil(length / 2));
  cv::Mat kernel = cv::Mat::zeros(2 * half + 1, 2 * half + 1, CV_32F);
  const cv::Point2d c(half, half), d = direction * (length / 2);
  cv::line(kernel, c - d, c + d, cv::Scalar(1.0), 1, cv::LINE_AA);
  return kernel / cv::sum(kernel)[0];
}

}  // namespace

ImperfectionOptions ImperfectionOptions::from_config(const core::Config& config) {
  const std::string s = "videogen.imperfections.";
  ImperfectionOptions o;
  for (const ScaledStrength& strength : kScaledStrengths) {
    o.*strength.field = config.get<double>(s + strength.key);
    core::require_input(o.*strength.field >= 0, "config " + s + strength.key + ": must be >= 0");
  }
  o.wobble_period_frames = config.get<double>(s + "wobble_period_frames");
  o.native_fps = config.get<double>(s + "native_fps");
  o.jpeg_quality = config.get<int>(s + "jpeg_quality");
  o.quality_min = config.get<double>(s + "quality_min");
  o.quality_max = config.get<double>(s + "quality_max");
  core::require_input(o.wobble_period_frames > 0,
                      "config " + s + "wobble_period_frames: must be positive");
  core::require_input(o.native_fps > 0, "config " + s + "native_fps: must be positive");
  core::require_input(o.jpeg_quality >= 0 && o.jpeg_quality <= 100,
                      "config " + s + "jpeg_quality: must be in 0..100 (0 = no compression)");
  core::require_input(0 <= o.quality_min && o.quality_min <= o.quality_max,
                      "config " + s + "quality_min/max: need 0 <= min <= max");
  return o;
}

ImperfectionOptions ImperfectionOptions::none() {
  ImperfectionOptions o;
  for (const ScaledStrength& strength : kScaledStrengths) o.*strength.field = 0.0;
  o.native_fps = 1e9;
  o.jpeg_quality = 0;
  return o;
}

WaveField::WaveField(std::uint64_t seed, double cycles_min, double cycles_max) {
  core::Random random(seed);
  for (Wave& w : waves_) {
    const double k = random.uniform(cycles_min, cycles_max), a = random.uniform(0, 2 * M_PI);
    const double b = random.uniform(0, 2 * M_PI);
    w.frequency = cv::Point2d(k * std::cos(a), k * std::sin(a));
    w.direction = cv::Point2d(std::cos(b), std::sin(b));
    w.phase = random.uniform(0, 2 * M_PI);
  }
}

cv::Point2d WaveField::at(const cv::Point2d& p, const cv::Point2d& origin, double length,
                          double amplitude, double phase) const {
  const cv::Point2d u = (p - origin) / std::max(length, 1.0);
  cv::Point2d d(0, 0);
  for (const Wave& w : waves_)
    d +=
        w.direction * (0.5 * amplitude * std::sin(2 * M_PI * w.frequency.dot(u) + w.phase + phase));
  return d;
}

CandidateImperfections::CandidateImperfections(const ImperfectionOptions& options,
                                               std::uint64_t seed, int frames, double fps)
    : options_(options),
      seed_(seed),
      frames_(frames),
      fps_(fps),
      wobble_(core::Random::derive(seed, kWobbleStream), kWobbleCyclesMin, kWobbleCyclesMax) {
  core::Random random(core::Random::derive(seed, kDrawStream));
  quality_ = random.uniform(options.quality_min, options.quality_max);
  for (double& d : channel_drift_) d = random.uniform(-1.0, 1.0);
  jitter_.assign(std::max(frames, 1), cv::Point2d(0, 0));
  flicker_.assign(std::max(frames, 1), 0.0);
  const double innovation = std::sqrt(1 - kJitterCorrelation * kJitterCorrelation);
  for (int t = 1; t < frames; ++t) {
    const cv::Point2d step(random.normal(), random.normal());
    jitter_[t] = kJitterCorrelation * jitter_[t - 1] + innovation * step;
    flicker_[t] = random.normal();
  }
}

double CandidateImperfections::scaled(double strength, int width) const {
  return strength * quality_ * width / kArtifactReferenceWidthPx;
}

double CandidateImperfections::gain(int t, int c) const {
  const double progress = frames_ > 1 ? static_cast<double>(t) / (frames_ - 1) : 0.0;
  return 1.0 + quality_ * options_.exposure_drift * channel_drift_[c] * progress;
}

double CandidateImperfections::ghost_weight(int t) const {
  if (t < 1 || options_.native_fps >= fps_) return 0.0;
  const double s = t * options_.native_fps / fps_;
  const double phase = s - std::floor(s);
  return std::min(phase, 1.0 - phase);
}

WaveField CandidateImperfections::boiling_field(int t) const {
  return WaveField(core::Random::derive(core::Random::derive(seed_, kBoilStream), t),
                   kBoilCyclesMin, kBoilCyclesMax);
}

std::pair<cv::Point2d, cv::Point2d> CandidateImperfections::displacements(
    int t, const ObjectRegion& region, const cv::Point2d& p, int width,
    const WaveField& boiling) const {
  const double length = std::max(region.box.width, region.box.height);
  const double phase = 2 * M_PI * t / options_.wobble_period_frames;
  return {wobble_.at(p, region.centroid, length, scaled(options_.wobble_px, width), phase),
          boiling.at(p, region.centroid, length, scaled(options_.boil_px, width), 0.0)};
}

cv::Point2d CandidateImperfections::object_displacement(int t, const ObjectRegion& region,
                                                        const cv::Point2d& p, int width) const {
  const auto [w, b] = displacements(t, region, p, width, boiling_field(t));
  return w + b;
}

void CandidateImperfections::apply_to_object(int t, const ObjectRegion& region,
                                             cv::Mat& bgr) const {
  if (t < 1 || region.box.empty()) return;
  const double wobble = scaled(options_.wobble_px, bgr.cols);
  const double boil = scaled(options_.boil_px, bgr.cols);
  const double flicker = 1.0 + quality_ * options_.flicker * flicker_.at(t);
  if (wobble <= 0 && boil <= 0 && flicker == 1.0) return;
  const double margin = std::max(3.0, 2 * wobble + 2);
  const cv::Rect roi = grown_box(region.box, static_cast<int>(std::ceil(margin)) + 1, bgr.size());
  const cv::Mat mask = region.mask(roi);
  const cv::Mat outside = outside_weight(mask, margin), inside = inside_weight(mask, 3.0);
  const WaveField boiling = boiling_field(t);
  cv::Mat map_x(roi.size(), CV_32F), map_y(roi.size(), CV_32F);
  for (int v = 0; v < roi.height; ++v)
    for (int u = 0; u < roi.width; ++u) {
      const cv::Point2d p(roi.x + u, roi.y + v);
      const auto [w, b] = displacements(t, region, p, bgr.cols, boiling);
      const cv::Point2d d = w * outside.at<float>(v, u) + b * inside.at<float>(v, u);
      map_x.at<float>(v, u) = static_cast<float>(p.x - d.x);
      map_y.at<float>(v, u) = static_cast<float>(p.y - d.y);
    }
  cv::Mat warped;
  cv::remap(bgr, warped, map_x, map_y, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  if (flicker != 1.0) {
    cv::Mat brighter;
    warped.convertTo(brighter, -1, flicker);
    brighter.copyTo(warped, mask);
  }
  warped.copyTo(bgr(roi));
}

void CandidateImperfections::blur_motion(const ObjectRegion& region, cv::Mat& bgr) const {
  if (region.box.empty() || previous_centroid_.x < 0) return;
  const cv::Point2d v = region.centroid - previous_centroid_;
  const double speed = std::hypot(v.x, v.y);
  const double length = quality_ * options_.blur_shutter * speed;
  if (length < 1.0) return;
  const int reach = static_cast<int>(std::ceil(length)) + 2;
  const cv::Rect roi = grown_box(region.box, reach, bgr.size());
  cv::Mat blurred, near;
  cv::filter2D(bgr(roi), blurred, -1, line_kernel(length, v / speed));
  cv::dilate(region.mask(roi), near, cv::Mat(), cv::Point(-1, -1), reach);
  blurred.copyTo(bgr(roi), near);
}

void CandidateImperfections::apply_to_image(int t, const ObjectRegion& region, cv::Mat& bgr) {
  if (t >= 1) blur_motion(region, bgr);
  previous_centroid_ = region.box.empty() ? cv::Point2d(-1, -1) : region.centroid;
  const bool ghosting = options_.native_fps < fps_;
  if (t < 1) {
    if (ghosting) previous_ = bgr.clone();
    return;
  }
  if (ghosting) {
    const cv::Mat unghosted = bgr.clone();
    const double w = ghost_weight(t);
    if (w > 0 && previous_.size() == bgr.size()) cv::addWeighted(bgr, 1 - w, previous_, w, 0, bgr);
    previous_ = unghosted;
  }
  if (options_.exposure_drift > 0)
    cv::multiply(bgr, cv::Scalar(gain(t, 0), gain(t, 1), gain(t, 2)), bgr);
  const cv::Point2d o = jitter(t) * scaled(options_.jitter_px, bgr.cols);
  if (o.x != 0 || o.y != 0) {
    const cv::Mat shift = (cv::Mat_<double>(2, 3) << 1, 0, o.x, 0, 1, o.y);
    cv::warpAffine(bgr, bgr, shift, bgr.size(), cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  }
  if (options_.jpeg_quality > 0) {
    std::vector<uchar> bytes;
    cv::imencode(".jpg", bgr, bytes, {cv::IMWRITE_JPEG_QUALITY, options_.jpeg_quality});
    bgr = cv::imdecode(bytes, cv::IMREAD_COLOR);
  }
}

nlohmann::json CandidateImperfections::frame_record(int t, int width) const {
  const double px = scaled(options_.jitter_px, width);
  return {{"jitter_px", {jitter(t).x * px, jitter(t).y * px}},
          {"gain_bgr", {gain(t, 0), gain(t, 1), gain(t, 2)}},
          {"ghost_weight", ghost_weight(t)}};
}

nlohmann::json CandidateImperfections::to_json() const {
  const ImperfectionOptions& o = options_;
  nlohmann::json record = {{"seed", seed_},
                           {"quality", quality_},
                           {"wobble_period_frames", o.wobble_period_frames},
                           {"native_fps", o.native_fps},
                           {"jpeg_quality", o.jpeg_quality},
                           {"pixel_sizes_for_width_px", kArtifactReferenceWidthPx}};
  for (const ScaledStrength& strength : kScaledStrengths)
    record[strength.key] = o.*strength.field * quality_;
  return record;
}

bool carries_imperfections(const nlohmann::json& record) {
  bool any = record.value("jpeg_quality", 0) > 0;
  for (const ScaledStrength& strength : kScaledStrengths)
    any |= record.value(strength.key, 0.0) > 0;
  return any;
}

}  // namespace gv2r::sim
