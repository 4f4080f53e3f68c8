#pragma once
// `run` ends with the trial report: after the trial (success, failure or a hardware fault)
// the report of its output folder is written there and its path printed as the last line.

#include <filesystem>
#include <functional>
#include <string>

namespace gv2r::app {

/// Calls `run` and returns its exit code; afterwards, when `run` (re)wrote out_dir/trial.json,
/// writes out_dir/report.html (joint limits from `urdf`) and prints "report: PATH". Rethrows
/// what `run` throws, after the report for a core::HardwareFault (the trial was recorded). A
/// report that cannot be written is a warning on stderr, not a change of the exit code.
int run_with_trial_report(const std::filesystem::path& out_dir, const std::string& urdf,
                          const std::function<int()>& run);

}  // namespace gv2r::app
