#pragma once
// What the three reproduced-style baselines share around their own motion estimate (the
// skeleton of their estimate() is baseline_estimator.hpp): the camera size, the object origin,
// opening a candidate, summarising it as a CandidateResult, the selection rule (the first candidate
// the method can process, in batch order: they have no geometric gate, only the semantic screening
// that ran before) and the diagnostics folder.

#include <chrono>
#include <functional>
#include <string>
#include <vector>

#include "core/anchors/anchor_set.hpp"
#include "core/common/stopwatch.hpp"
#include "core/config/config.hpp"
#include "core/io/scene_bundle.hpp"
#include "core/io/video_source.hpp"
#include "core/pipeline/candidate_source.hpp"
#include "core/pipeline/verify_run.hpp"
#include "core/tracking/tracking_params.hpp"

namespace gv2r::exp {

using Clock = core::SteadyClock;
using core::seconds_since;

/// What a baseline made of one candidate.
struct CandidateOutcome {
  core::CandidateResult result;  ///< `accepted` is set by select_first_processable
  /// One sample per video frame; empty when the candidate could not be processed
  /// (result.reject_reason says why).
  std::vector<core::MotionSample> motion;
};

/// Processes one candidate; adds its time to the timings. Throws InputError on bad files.
using ProcessCandidate =
    std::function<CandidateOutcome(const core::CandidateVideo& candidate, core::VerifyTimings&)>;

/// Runs `process` over `batch` in order until one candidate yields a motion: that one is
/// accepted and selected (run.result.selected, run.result.motion); those before it keep their
/// reject reasons; those after it are listed as not evaluated. Appends to run.result.candidates.
void select_first_processable(const std::vector<core::CandidateVideo>& batch,
                              const ProcessCandidate& process, core::VerifyRun& run);

/// A processed candidate: frames and their statistics (core/verify/candidate_statistics:
/// r_valid, L_invalid, e_mean, e_max; the reprojection errors are diagnostics, no gate).
core::CandidateResult summarise_candidate(const std::string& name,
                                          std::vector<core::FrameEstimate> frames);

/// A candidate the method cannot use, with the reason.
core::CandidateResult rejected_candidate(const std::string& name, const std::string& reason);

/// The observation's image size (the camera size every candidate video is mapped to).
cv::Size camera_size(const core::SceneBundle& observation);

/// The mean of the points' first-frame 3D positions (camera frame): the object origin the
/// motion is fitted about. `points` must not be empty.
Eigen::Vector3d mean_p_camera(const core::AnchorSet& points);

/// Opens the candidate's video at the observation's camera size with the `tracking` section's
/// fit mode. Throws InputError naming the file.
core::VideoSource open_candidate_video(const core::CandidateVideo& candidate,
                                       const core::SceneBundle& observation,
                                       const core::TrackingParams& tracking);

/// The tracking parameters a baseline uses: the `tracking` section, switched to external
/// tracks when options.tracks_dir is set (as run_verify does).
core::TrackingParams baseline_tracking_params(const core::Config& config,
                                              const core::VerifyRunOptions& options);

/// Checks that every candidate of `batch` has an estimated depth video (the method `method`
/// cannot run without one: bad input, not a rejected candidate). Throws core::InputError
/// "<method>: candidate '<name>' has no estimated depth video (mono_depth)".
void require_mono_depth(const std::vector<core::CandidateVideo>& batch, const std::string& method);

/// Writes anchors.json, result.json and config.yaml into options.out_dir (nothing when empty).
void write_baseline_diagnostics(const core::VerifyRunOptions& options, const core::VerifyRun& run,
                                const core::Config& config);

}  // namespace gv2r::exp
