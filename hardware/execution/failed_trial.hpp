#pragma once
// trial.json of a trial that ended in an exception (bad input found late, a hardware fault,
// an internal error): the trial's identity, "success": false, "failure": "error", the message
// in "failure_detail", the stage it reached in "stage" and the kind of error in "error_kind"
// (bad_input, hardware_fault, internal). Written so that an output folder always holds a
// trial.json that says how the trial ended (docs/architecture.md "trial.json").

#include <exception>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "hardware/execution/trial_runner.hpp"

namespace gv2r::hw {

nlohmann::json failed_trial_json(const TrialSetup& setup, const std::string& stage,
                                 const std::exception_ptr& error);

/// Writes failed_trial_json(setup, core::current_stage(), error) to `out_dir`/trial.json and
/// logs it; never throws (the original error is what the caller rethrows).
void write_failed_trial(const std::filesystem::path& out_dir, const TrialSetup& setup,
                        const std::exception_ptr& error) noexcept;

/// Runs `body`; when it throws, writes the failed trial.json into `out_dir` and rethrows.
template <typename Body>
auto with_failed_trial_record(const std::filesystem::path& out_dir, const TrialSetup& setup,
                              Body&& body) -> decltype(body()) {
  try {
    return body();
  } catch (...) {
    write_failed_trial(out_dir, setup, std::current_exception());
    throw;
  }
}

}  // namespace gv2r::hw
