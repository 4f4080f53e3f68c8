#include "sim/videogen/artifacts.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/common/error.hpp"

namespace gv2r::sim {
namespace {

// Pixel sizes are for a kArtifactReferenceWidthPx wide video and scale with the width.
constexpr double kReferenceWidthPx = kArtifactReferenceWidthPx;
constexpr double kDriftMaxPx = 24.0;
constexpr double kNonRigidMaxPx = 30.0;
constexpr double kScaleMax = 0.35;
constexpr double kShakeMaxPx = 8.0;
constexpr double kShakeMaxRad = 0.0105;
constexpr double kTeleportMaxM = 0.12;
constexpr double kSinkMaxM = 0.10;
constexpr double kIdentityHueMinDeg = 60.0, kIdentityHueSpanDeg = 60.0;

/// 0 before the range, rising linearly to 1 at its end (growth over the range).
double ramp(const Artifact& a, int t) {
  if (t < a.first_frame) return 0.0;
  if (a.last_frame <= a.first_frame) return 1.0;
  return std::clamp(static_cast<double>(t - a.first_frame + 1) / (a.last_frame - a.first_frame + 1),
                    0.0, 1.0);
}

bool active(const Artifact& a, int t) { return t >= 1 && t >= a.first_frame && t <= a.last_frame; }

/// Two random unit-ish numbers per artifact from its seed (directions, phases).
std::vector<double> draws(const Artifact& a, int count) {
  core::Random random(core::Random::derive(a.seed, 0xa71f));
  std::vector<double> out(count);
  for (double& v : out) v = random.uniform();
  return out;
}

void drift(const Artifact& a, int t, const ObjectRegion& region, cv::Mat& bgr) {
  // The largest visible part slides: its pixels show the image shifted by offset(t).
  const core::PartMask* part = nullptr;
  int best = 0;
  for (const auto& p : region.parts) {
    const int n = cv::countNonZero(p.mask);
    if (n > best) best = n, part = &p;
  }
  if (!part) return;
  const auto d = draws(a, 1);
  const double angle = 2 * M_PI * d[0];
  const double offset = a.severity * kDriftMaxPx * ramp(a, t) * bgr.cols / kReferenceWidthPx;
  const cv::Mat shift =
      (cv::Mat_<double>(2, 3) << 1, 0, offset * std::cos(angle), 0, 1, offset * std::sin(angle));
  cv::Mat moved;
  cv::warpAffine(bgr, moved, shift, bgr.size(), cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  moved.copyTo(bgr, part->mask);
}

void nonrigid(const Artifact& a, int t, const ObjectRegion& region, cv::Mat& bgr) {
  if (region.box.empty()) return;
  const cv::Rect roi = grown_box(region.box, std::max(3, bgr.cols / 50), bgr.size());
  const auto d = draws(a, 3);
  const double amplitude = a.severity * kNonRigidMaxPx * ramp(a, t) * bgr.cols / kReferenceWidthPx;
  const double wavelength = 0.5 * std::max(roi.width, roi.height);
  cv::Mat map_x(roi.size(), CV_32F), map_y(roi.size(), CV_32F);
  for (int v = 0; v < roi.height; ++v)
    for (int u = 0; u < roi.width; ++u) {
      // A smooth bump keeps the warp continuous at the region's border.
      const double window = std::pow(std::sin(M_PI * (u + 0.5) / roi.width), 2) *
                            std::pow(std::sin(M_PI * (v + 0.5) / roi.height), 2);
      const double dx = amplitude * window * std::sin(2 * M_PI * (v / wavelength + d[0]));
      const double dy =
          amplitude * window *
          std::sin(2 * M_PI * (u / wavelength + d[1]) + 2 * M_PI * d[2] * v / roi.height);
      map_x.at<float>(v, u) = static_cast<float>(roi.x + u + dx);
      map_y.at<float>(v, u) = static_cast<float>(roi.y + v + dy);
    }
  cv::Mat warped;
  cv::remap(bgr, warped, map_x, map_y, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  warped.copyTo(bgr(roi));
}

void occlusion(const Artifact& a, const ObjectRegion& region, cv::Mat& bgr) {
  if (region.box.empty()) return;
  // A floating hand: palm ellipse and four fingers, skin colour with shading, covering the
  // object's centre and most of its extent.
  const auto d = draws(a, 2);
  const double size = std::max(region.box.width, region.box.height);
  const cv::Point2d c =
      region.centroid + cv::Point2d((d[0] - 0.5) * 0.2 * size, (d[1] - 0.5) * 0.2 * size);
  const double palm = (0.45 + 0.25 * a.severity) * size;
  const cv::Scalar skin(120, 160, 215), shade(100, 135, 190);
  cv::ellipse(bgr, c, cv::Size2d(palm, palm * 0.8), 0, 0, 360, skin, cv::FILLED, cv::LINE_AA);
  cv::ellipse(bgr, c + cv::Point2d(palm * 0.15, palm * 0.1), cv::Size2d(palm * 0.6, palm * 0.45), 0,
              0, 360, shade, cv::FILLED, cv::LINE_AA);
  for (int f = 0; f < 4; ++f) {
    const double angle = -M_PI / 2 + (f - 1.5) * 0.35;
    const cv::Point2d tip = c + cv::Point2d(std::cos(angle), std::sin(angle)) * palm * 1.5;
    cv::line(bgr, c, tip, skin, std::max(2, static_cast<int>(palm * 0.28)), cv::LINE_AA);
  }
}

void scale(const Artifact& a, int t, const ObjectRegion& region, const cv::Mat& background,
           cv::Mat& bgr) {
  if (region.box.empty()) return;
  const double sign = a.variant == "shrink" ? -1.0 : 1.0;
  const double factor = 1.0 + sign * a.severity * kScaleMax * ramp(a, t);
  const cv::Mat M = cv::getRotationMatrix2D(region.centroid, 0.0, factor);
  cv::Mat object, mask;
  cv::warpAffine(bgr, object, M, bgr.size(), cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  cv::warpAffine(region.mask, mask, M, bgr.size(), cv::INTER_NEAREST, cv::BORDER_CONSTANT, 0);
  if (!background.empty()) background.copyTo(bgr, region.mask);
  object.copyTo(bgr, mask);
}

void shake(const Artifact& a, int t, cv::Mat& bgr) {
  const auto d = draws(a, 6);
  const double amplitude = a.severity * kShakeMaxPx * bgr.cols / kReferenceWidthPx;
  const double dx = amplitude * (0.6 * std::sin(1.7 * t + 2 * M_PI * d[0]) +
                                 0.4 * std::sin(4.1 * t + 2 * M_PI * d[1]));
  const double dy = amplitude * (0.6 * std::sin(2.3 * t + 2 * M_PI * d[2]) +
                                 0.4 * std::sin(3.7 * t + 2 * M_PI * d[3]));
  const double angle_deg =
      a.severity * kShakeMaxRad * std::sin(2.9 * t + 2 * M_PI * d[4]) * 180.0 / M_PI;
  cv::Mat M =
      cv::getRotationMatrix2D(cv::Point2f(bgr.cols / 2.0f, bgr.rows / 2.0f), angle_deg, 1.0);
  M.at<double>(0, 2) += dx;
  M.at<double>(1, 2) += dy;
  cv::Mat out;
  cv::warpAffine(bgr, out, M, bgr.size(), cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  bgr = out;
}

void vanish(const ObjectRegion& region, const cv::Mat& background, cv::Mat& bgr) {
  if (region.box.empty() || background.empty()) return;
  cv::Mat around;
  cv::dilate(region.mask, around, cv::Mat(), cv::Point(-1, -1), 2);
  background.copyTo(bgr, around);
}

void duplicate(const Artifact& a, const ObjectRegion& region, cv::Mat& bgr) {
  if (region.box.empty()) return;
  const auto d = draws(a, 1);
  const double angle = 2 * M_PI * d[0];
  const double offset = (0.6 + 0.4 * a.severity) * std::max(region.box.width, region.box.height);
  const cv::Mat shift =
      (cv::Mat_<double>(2, 3) << 1, 0, offset * std::cos(angle), 0, 1, offset * std::sin(angle));
  cv::Mat copy, mask;
  cv::warpAffine(bgr, copy, shift, bgr.size(), cv::INTER_LINEAR, cv::BORDER_CONSTANT);
  cv::warpAffine(region.mask, mask, shift, bgr.size(), cv::INTER_NEAREST, cv::BORDER_CONSTANT, 0);
  copy.copyTo(bgr, mask);
}

void identity(const Artifact& a, const ObjectRegion& region, cv::Mat& bgr) {
  if (region.box.empty()) return;
  cv::Mat hsv;
  cv::cvtColor(bgr(region.box), hsv, cv::COLOR_BGR2HSV);  // hue 0..180 = 0..360 deg
  const int turn =
      static_cast<int>(std::lround((kIdentityHueMinDeg + kIdentityHueSpanDeg * a.severity) / 2.0));
  for (int v = 0; v < hsv.rows; ++v)
    for (int u = 0; u < hsv.cols; ++u) {
      cv::Vec3b& p = hsv.at<cv::Vec3b>(v, u);
      p[0] = static_cast<uchar>((p[0] + turn) % 180);
      p[1] = static_cast<uchar>(std::max<int>(p[1], 120));  // a grey part takes colour too
    }
  cv::Mat turned;
  cv::cvtColor(hsv, turned, cv::COLOR_HSV2BGR);
  turned.copyTo(bgr(region.box), region.mask(region.box));
}

/// The poses of frames first..last displaced by `offset(t)` (base frame).
std::vector<core::Pose> displaced(const Artifact& a, const std::vector<core::Pose>& T_base_object,
                                  const Eigen::Vector3d& full_offset, bool growing) {
  std::vector<core::Pose> out = T_base_object;
  for (int t = std::max(1, a.first_frame); t < static_cast<int>(out.size()); ++t) {
    const double share = growing ? ramp(a, t) : 1.0;
    out[t].translation() += share * full_offset;
  }
  return out;
}

}  // namespace

const std::vector<ArtifactKind>& artifact_kinds() {
  static const std::vector<ArtifactKind> kinds = {
      ArtifactKind::kDrift,     ArtifactKind::kNonRigid,     ArtifactKind::kOcclusion,
      ArtifactKind::kScale,     ArtifactKind::kShake,        ArtifactKind::kWrongSemantics,
      ArtifactKind::kTeleport,  ArtifactKind::kThroughTable, ArtifactKind::kVanish,
      ArtifactKind::kDuplicate, ArtifactKind::kIdentity};
  return kinds;
}

std::string artifact_kind_name(ArtifactKind kind) {
  switch (kind) {
    case ArtifactKind::kDrift:
      return "drift";
    case ArtifactKind::kNonRigid:
      return "nonrigid";
    case ArtifactKind::kOcclusion:
      return "occlusion";
    case ArtifactKind::kScale:
      return "scale";
    case ArtifactKind::kShake:
      return "shake";
    case ArtifactKind::kWrongSemantics:
      return "wrong_semantics";
    case ArtifactKind::kTeleport:
      return "teleport";
    case ArtifactKind::kThroughTable:
      return "through_table";
    case ArtifactKind::kVanish:
      return "vanish";
    case ArtifactKind::kDuplicate:
      return "duplicate";
    case ArtifactKind::kIdentity:
      return "identity";
  }
  return "?";
}

ArtifactKind parse_artifact_kind(const std::string& text, const std::string& what) {
  for (const ArtifactKind kind : artifact_kinds())
    if (artifact_kind_name(kind) == text) return kind;
  std::string known;
  for (const ArtifactKind kind : artifact_kinds())
    known += (known.empty() ? "" : ", ") + artifact_kind_name(kind);
  throw core::InputError(what + ": unknown artifact kind '" + text + "' (" + known + ")");
}

bool is_semantic_failure(ArtifactKind kind) {
  return kind == ArtifactKind::kWrongSemantics || kind == ArtifactKind::kIdentity;
}

nlohmann::json to_json(const Artifact& a) {
  return {{"kind", artifact_kind_name(a.kind)},
          {"severity", a.severity},
          {"first_frame", a.first_frame},
          {"last_frame", a.last_frame},
          {"seed", a.seed},
          {"variant", a.variant}};
}

Artifact make_artifact(Artifact a, int frames, core::Random& random) {
  core::require_input(
      a.severity >= 0.0 && a.severity <= 1.0,
      "videogen artifact " + artifact_kind_name(a.kind) + ": severity must be in [0, 1]");
  a.seed = static_cast<std::uint64_t>(random.uniform() * 9007199254740992.0);
  if (a.first_frame < 0) {
    switch (a.kind) {
      case ArtifactKind::kOcclusion:
      case ArtifactKind::kVanish: {
        const int length =
            std::max(2, static_cast<int>(std::lround((0.2 + 0.5 * a.severity) * frames)));
        a.first_frame = 1 + random.index(std::max(1, frames - length));
        a.last_frame = std::min(frames - 1, a.first_frame + length - 1);
        break;
      }
      case ArtifactKind::kShake:
      case ArtifactKind::kWrongSemantics:
        a.first_frame = 1, a.last_frame = frames - 1;
        break;
      case ArtifactKind::kTeleport:
      case ArtifactKind::kIdentity:  // at once, in the middle third
        a.first_frame = std::max(1, frames / 3) + random.index(std::max(1, frames / 3));
        a.last_frame = frames - 1;
        break;
      default:  // onset in the first third, growing until the end
        a.first_frame = 1 + random.index(std::max(1, frames / 3));
        a.last_frame = frames - 1;
    }
  }
  core::require_input(
      a.first_frame >= 1 && a.last_frame >= a.first_frame && a.last_frame < frames,
      "videogen artifact " + artifact_kind_name(a.kind) + ": frame range outside 1..frames-1");
  if (a.variant.empty()) {
    if (a.kind == ArtifactKind::kWrongSemantics)
      a.variant = random.uniform() < 0.5 ? "reversed" : "mirrored";
    if (a.kind == ArtifactKind::kScale) a.variant = random.uniform() < 0.5 ? "grow" : "shrink";
  }
  return a;
}

std::vector<Artifact> sample_artifacts(const ArtifactSampling& s, int frames,
                                       core::Random& random) {
  std::vector<Artifact> out;
  if (random.uniform() < s.clean_fraction) return out;
  const int count = 1 + random.index(std::max(1, s.max_artifacts));
  std::vector<double> weights = s.weights;
  for (int k = 0; k < count; ++k) {
    double total = 0;
    for (double w : weights) total += w;
    if (total <= 0) break;
    double pick = random.uniform() * total;
    size_t kind = 0;
    while (kind + 1 < weights.size() && pick >= weights[kind]) pick -= weights[kind++];
    weights[kind] = 0;  // distinct kinds
    Artifact a;
    a.kind = artifact_kinds()[kind];
    a.severity = random.uniform(s.severity_min, s.severity_max);
    out.push_back(make_artifact(a, frames, random));
  }
  return out;
}

std::vector<core::Pose> apply_script_artifact(const Artifact& a,
                                              const std::vector<core::Pose>& T_base_object) {
  if (T_base_object.empty()) return T_base_object;
  if (a.kind == ArtifactKind::kTeleport) {
    const double angle = 2 * M_PI * draws(a, 1)[0];
    const Eigen::Vector3d jump =
        a.severity * kTeleportMaxM * Eigen::Vector3d(std::cos(angle), std::sin(angle), 0);
    return displaced(a, T_base_object, jump, false);
  }
  if (a.kind == ArtifactKind::kThroughTable)
    return displaced(a, T_base_object, Eigen::Vector3d(0, 0, -a.severity * kSinkMaxM), true);
  if (a.kind != ArtifactKind::kWrongSemantics) return T_base_object;
  const double angle = a.variant == "mirrored" ? M_PI / 2 : M_PI;
  core::Pose turn = core::Pose::Identity();
  turn.linear() = Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector3d p0 = T_base_object.front().translation();
  turn.translation() = p0 - turn.linear() * p0;
  const core::Pose T0_inverse = T_base_object.front().inverse();
  std::vector<core::Pose> out;
  for (const auto& T : T_base_object)
    out.push_back(turn * (T * T0_inverse) * turn.inverse() * T_base_object.front());
  return out;
}

cv::Rect grown_box(const cv::Rect& box, int margin, const cv::Size& size) {
  return cv::Rect(box.x - margin, box.y - margin, box.width + 2 * margin, box.height + 2 * margin) &
         cv::Rect(0, 0, size.width, size.height);
}

ObjectRegion object_region(const std::vector<core::PartMask>& parts) {
  ObjectRegion region;
  region.parts = parts;
  for (const auto& p : parts) {
    if (region.mask.empty()) region.mask = cv::Mat::zeros(p.mask.size(), CV_8U);
    region.mask |= p.mask;
  }
  if (region.mask.empty()) return region;
  region.box = cv::boundingRect(region.mask);
  const cv::Moments m = cv::moments(region.mask, true);
  if (m.m00 > 0) region.centroid = cv::Point2d(m.m10 / m.m00, m.m01 / m.m00);
  return region;
}

bool needs_background(const Artifact& a, int t) {
  return (a.kind == ArtifactKind::kScale || a.kind == ArtifactKind::kVanish) && active(a, t);
}

void apply_image_artifact(const Artifact& a, int t, int /*frames*/, const ObjectRegion& region,
                          const cv::Mat& background, cv::Mat& bgr) {
  if (!active(a, t)) return;
  switch (a.kind) {
    case ArtifactKind::kDrift:
      drift(a, t, region, bgr);
      break;
    case ArtifactKind::kNonRigid:
      nonrigid(a, t, region, bgr);
      break;
    case ArtifactKind::kOcclusion:
      occlusion(a, region, bgr);
      break;
    case ArtifactKind::kScale:
      scale(a, t, region, background, bgr);
      break;
    case ArtifactKind::kShake:
      shake(a, t, bgr);
      break;
    case ArtifactKind::kVanish:
      vanish(region, background, bgr);
      break;
    case ArtifactKind::kDuplicate:
      duplicate(a, region, bgr);
      break;
    case ArtifactKind::kIdentity:
      identity(a, region, bgr);
      break;
    case ArtifactKind::kWrongSemantics:
    case ArtifactKind::kTeleport:
    case ArtifactKind::kThroughTable:
      break;  // script space
  }
}

}  // namespace gv2r::sim
