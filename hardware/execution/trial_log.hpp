#pragma once
// What the trial runner says about each stage as it ends (core/common/stage_log.hpp): one short
// line per stage outcome, and one per semantic-screen verdict.

#include <string>

#include "core/io/scene_bundle.hpp"
#include "core/pipeline/plan.hpp"
#include "core/pipeline/semantic_screen.hpp"
#include "hardware/execution/executor.hpp"

namespace gv2r::hw {

/// "640x480, parts body, lid: \"lift the lid\"".
std::string snapshot_summary(const core::SceneBundle& observation);
/// "5 candidates (0-4 of budget 15)".
std::string draw_label(int count, int drawn_before, int budget);
/// Logs "screen c1: pass" or "screen c1: rejected (reason)" at info.
void log_screen_verdict(const std::string& name, const core::ScreenVerdict& verdict);
/// "feasible: grasp S 0.83 (12 of 40 mask-valid), IK 60 of 60 frames, 4.1 s" or why not.
std::string plan_summary(const core::Plan& plan);
/// "completed, 41 samples, depth error 0.3 mm RMS" or the failure and its detail.
std::string execution_summary(const ExecutionResult& execution);

}  // namespace gv2r::hw
