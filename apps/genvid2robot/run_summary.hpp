#pragma once
// What `run` says at the end of a trial: the trial's identity, every candidate's verdict (the
// semantic screen, or accepted / rejected with the reason), why the selected candidate won (the
// terms of its score), the errors, the task check, the timings and the outcome (the final line).

#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/verify/verify_params.hpp"
#include "hardware/execution/trial_runner.hpp"

namespace gv2r::app {

/// Logs the summary (core/common/log.hpp: result lines, the outcome as the final line).
void log_run_summary(const hw::TrialResult& result, const nlohmann::json& trial,
                     const core::VerifyParams& params, const std::filesystem::path& out);

}  // namespace gv2r::app
