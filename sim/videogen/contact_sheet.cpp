#include "sim/videogen/contact_sheet.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/common/error.hpp"
#include "core/common/text_strip.hpp"
#include "core/io/json_file.hpp"
#include "core/io/video_source.hpp"
#include "sim/videogen/artifacts.hpp"
#include "sim/videogen/imperfections.hpp"

namespace gv2r::sim {
namespace {

constexpr double kFont = 0.45;
constexpr int kBarHeight = 10;

// One colour per artifact kind (BGR), so that a kind looks the same on every sheet.
cv::Scalar kind_colour(ArtifactKind kind) {
  switch (kind) {
    case ArtifactKind::kDrift:
      return {60, 160, 255};
    case ArtifactKind::kNonRigid:
      return {200, 80, 200};
    case ArtifactKind::kOcclusion:
      return {120, 160, 215};
    case ArtifactKind::kScale:
      return {60, 200, 60};
    case ArtifactKind::kShake:
      return {230, 180, 40};
    case ArtifactKind::kWrongSemantics:
      return {40, 40, 230};
    case ArtifactKind::kTeleport:
      return {255, 255, 255};
    case ArtifactKind::kThroughTable:
      return {30, 90, 140};
    case ArtifactKind::kVanish:
      return {128, 128, 128};
    case ArtifactKind::kDuplicate:
      return {200, 200, 40};
    case ArtifactKind::kIdentity:
      return {180, 40, 120};
  }
  return {200, 200, 200};
}

std::string describe(const nlohmann::json& artifact) {
  const std::string variant = artifact.value("variant", "");
  char text[160];
  std::snprintf(text, sizeof(text), "%s%s%s  severity %.2f  frames %d-%d",
                artifact.at("kind").get<std::string>().c_str(), variant.empty() ? "" : " ",
                variant.c_str(), artifact.at("severity").get<double>(),
                artifact.at("first_frame").get<int>(), artifact.at("last_frame").get<int>());
  return text;
}

// The row of sampled frames, each with its index on a strip.
cv::Mat thumbnail_row(const std::vector<cv::Mat>& frames, const std::vector<int>& shown) {
  const cv::Size size(kContactSheetThumbWidth,
                      std::max(1, frames.front().rows * kContactSheetThumbWidth /
                                      std::max(1, frames.front().cols)));
  cv::Mat row(size.height, size.width * kContactSheetFrames, CV_8UC3, cv::Scalar(40, 40, 40));
  for (size_t i = 0; i < shown.size(); ++i) {
    cv::Mat cell = row(cv::Rect(static_cast<int>(i) * size.width, 0, size.width, size.height));
    cv::resize(frames[static_cast<size_t>(shown[i])], cell, size, 0, 0, cv::INTER_AREA);
    core::draw_text_strip(cell, "t " + std::to_string(shown[i]), kFont);
  }
  return row;
}

// One timeline row: the artifact's range as a bar, the sampled frames ticked, its description.
cv::Mat timeline_row(const nlohmann::json& artifact, int frames, int width,
                     const std::vector<int>& shown) {
  cv::Mat row(kBarHeight + 24, width, CV_8UC3, cv::Scalar(255, 255, 255));
  const std::string kind = artifact.at("kind").get<std::string>();
  const int first = artifact.at("first_frame").get<int>();
  const int last = artifact.at("last_frame").get<int>();
  core::require_input(first >= 0 && first <= last && last < frames,
                      "contact sheet: artifact " + kind + " frames " + std::to_string(first) + "-" +
                          std::to_string(last) + " outside the video's " + std::to_string(frames) +
                          " frames");
  cv::rectangle(row, cv::Rect(0, 0, width, kBarHeight), cv::Scalar(225, 225, 225), cv::FILLED);
  const auto [x0, x1] = contact_sheet_span(first, last, frames, width);
  cv::rectangle(row, cv::Rect(x0, 0, x1 - x0, kBarHeight),
                kind_colour(parse_artifact_kind(kind, "contact sheet: artifact kind")), cv::FILLED);
  for (const int t : shown) {
    const auto [t0, t1] = contact_sheet_span(t, t, frames, width);
    cv::line(row, {(t0 + t1) / 2, 0}, {(t0 + t1) / 2, kBarHeight - 1}, cv::Scalar(0, 0, 0));
  }
  cv::putText(row, describe(artifact), {4, kBarHeight + 17}, cv::FONT_HERSHEY_SIMPLEX, kFont,
              cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  return row;
}

/// ", imperfections at quality 0.77" when the candidate carries any (ground truth
/// "imperfections"), else nothing.
std::string imperfections_label(const nlohmann::json& ground_truth) {
  const auto found = ground_truth.find("imperfections");
  if (found == ground_truth.end() || !carries_imperfections(*found)) return "";
  char text[64];
  std::snprintf(text, sizeof(text), ", imperfections at quality %.2f",
                found->value("quality", 1.0));
  return text;
}

}  // namespace

std::vector<int> contact_sheet_frames(int frames) {
  std::vector<int> shown;
  if (frames <= 0) return shown;
  const int n = std::min(frames, kContactSheetFrames);
  for (int i = 0; i < n; ++i)
    shown.push_back(n == 1 ? 0 : static_cast<int>(std::lround(i * (frames - 1.0) / (n - 1))));
  return shown;
}

std::pair<int, int> contact_sheet_span(int first, int last, int frames, int width) {
  const double per_frame = static_cast<double>(width) / std::max(1, frames);
  return {static_cast<int>(std::lround(first * per_frame)),
          static_cast<int>(std::lround((last + 1) * per_frame))};
}

cv::Mat candidate_contact_sheet(const std::vector<cv::Mat>& frames_bgr,
                                const nlohmann::json& ground_truth) {
  core::require_input(!frames_bgr.empty(), "contact sheet: the video has no frames");
  const int frames = static_cast<int>(frames_bgr.size());
  const std::vector<int> shown = contact_sheet_frames(frames);
  std::vector<cv::Mat> rows{thumbnail_row(frames_bgr, shown)};
  const int width = rows.front().cols;
  const nlohmann::json& artifacts = ground_truth.at("artifacts");
  cv::Mat header(24, width, CV_8UC3, cv::Scalar(0, 0, 0));
  const std::string name = ground_truth.value("name", "candidate");
  core::draw_text_strip(header,
                        name + ": " + std::to_string(frames) + " frames, " +
                            (artifacts.empty() ? std::string("clean")
                                               : std::to_string(artifacts.size()) + " artifact" +
                                                     (artifacts.size() == 1 ? "" : "s")) +
                            imperfections_label(ground_truth),
                        0.55);
  rows.insert(rows.begin(), header);
  for (const auto& artifact : artifacts)
    rows.push_back(timeline_row(artifact, frames, width, shown));
  cv::Mat sheet;
  cv::vconcat(rows, sheet);
  return sheet;
}

void write_contact_sheets(const std::vector<core::CandidateVideo>& videos,
                          const std::filesystem::path& ground_truth_dir,
                          const std::filesystem::path& out_dir) {
  std::filesystem::create_directories(out_dir);
  for (const core::CandidateVideo& video : videos) {
    const nlohmann::json truth = core::read_json_file(ground_truth_dir / (video.name + ".json"));
    const cv::Size size(truth.at("width").get<int>(), truth.at("height").get<int>());
    core::VideoSource source(video.video, size, core::FitMode::none);
    std::vector<cv::Mat> frames;
    cv::Mat frame;
    while (source.read(frame)) frames.push_back(frame.clone());
    const std::filesystem::path png = out_dir / (video.name + ".png");
    core::require_input(cv::imwrite(png.string(), candidate_contact_sheet(frames, truth)),
                        png.string() + ": cannot write the contact sheet");
  }
}

}  // namespace gv2r::sim
