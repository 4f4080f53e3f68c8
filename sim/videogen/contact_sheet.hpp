#pragma once
// What the generated-video stand-in made of a candidate, as one picture
// (`sim videogen --contact-sheet`): kContactSheetFrames evenly spaced frames in a row (the first
// and the last included), each labelled with its frame index, above the video's timeline with
// one row per artifact of its ground truth: the artifact named (kind, variant, severity, frame
// range) and its frame range drawn as a bar in the kind's colour, the sampled frames ticked on
// it. A candidate without artifacts says "clean".

#include <filesystem>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <vector>

#include "core/pipeline/candidate_source.hpp"

namespace gv2r::sim {

inline constexpr int kContactSheetFrames = 8;
inline constexpr int kContactSheetThumbWidth = 160;  ///< px per sampled frame

/// The frame indices a sheet shows for a video of `frames` frames (evenly spaced, first and
/// last included; every frame when there are fewer than kContactSheetFrames).
std::vector<int> contact_sheet_frames(int frames);

/// The timeline's x range [x0, x1) of frames [first, last] of a `frames`-frame video on a sheet
/// `width` px wide.
std::pair<int, int> contact_sheet_span(int first, int last, int frames, int width);

/// The sheet of one candidate: `frames_bgr` its decoded frames (CV_8UC3, all of one size),
/// `ground_truth` its ground-truth record (SimVideoGenerator's format: name, artifacts[]).
/// Throws core::InputError when there are no frames or an artifact's range lies outside them.
cv::Mat candidate_contact_sheet(const std::vector<cv::Mat>& frames_bgr,
                                const nlohmann::json& ground_truth);

/// Decodes each candidate's video, reads `<ground_truth_dir>/<name>.json` and writes
/// `<out_dir>/<name>.png`. Throws core::InputError when a file cannot be read or written.
void write_contact_sheets(const std::vector<core::CandidateVideo>& videos,
                          const std::filesystem::path& ground_truth_dir,
                          const std::filesystem::path& out_dir);

}  // namespace gv2r::sim
