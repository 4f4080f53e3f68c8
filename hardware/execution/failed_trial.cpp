#include "hardware/execution/failed_trial.hpp"

#include "core/common/build_commit.hpp"
#include "core/common/error.hpp"
#include "core/common/log.hpp"
#include "core/io/json_file.hpp"
#include "core/pipeline/trial_failure.hpp"

namespace gv2r::hw {
namespace {

std::pair<std::string, std::string> describe(const std::exception_ptr& error) {
  try {
    if (error) std::rethrow_exception(error);
  } catch (const core::InputError& e) {
    return {"bad_input", e.what()};
  } catch (const core::HardwareFault& e) {
    return {"hardware_fault", e.what()};
  } catch (const std::exception& e) {
    return {"internal", e.what()};
  } catch (...) {
    return {"internal", "non-standard exception"};
  }
  return {"internal", "unknown error"};
}

}  // namespace

nlohmann::json failed_trial_json(const TrialSetup& setup, const std::string& stage,
                                 const std::exception_ptr& error) {
  const auto [kind, message] = describe(error);
  return {{"task", setup.task},
          {"method", setup.method},
          {"seed", setup.seed},
          {"perturb", setup.perturb},
          {"commit", std::string(core::build_commit())},
          {"success", false},
          {"failure", std::string(to_string(core::TrialFailure::error))},
          {"failure_detail", message},
          {"error_kind", kind},
          {"stage", stage.empty() ? "setup" : stage},
          {"candidates_drawn", 0},
          {"selected", nullptr},
          {"candidates", nlohmann::json::array()},
          {"motion_error", nullptr},
          {"execution_error", nullptr},
          {"task_check", nullptr}};
}

void write_failed_trial(const std::filesystem::path& out_dir, const TrialSetup& setup,
                        const std::exception_ptr& error) noexcept {
  try {
    if (out_dir.empty()) return;
    const nlohmann::json j = failed_trial_json(setup, core::current_stage(), error);
    std::filesystem::create_directories(out_dir);
    core::write_json_file(out_dir / "trial.json", j);
    core::log_detail("trial.json: failed at stage " + j["stage"].get<std::string>() + " (" +
                     j["error_kind"].get<std::string>() +
                     "): " + j["failure_detail"].get<std::string>());
  } catch (...) {  // the original error matters more than a failed record of it
  }
}

}  // namespace gv2r::hw
