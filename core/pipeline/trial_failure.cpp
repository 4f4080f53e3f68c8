#include "core/pipeline/trial_failure.hpp"

#include <array>

#include "core/common/error.hpp"

namespace gv2r::core {
namespace {

constexpr std::size_t kCount = static_cast<std::size_t>(TrialFailure::error) + 1;

constexpr std::array<TrialFailure, kCount> every_value() {
  std::array<TrialFailure, kCount> values{};
  for (std::size_t i = 0; i < kCount; ++i) values[i] = static_cast<TrialFailure>(i);
  return values;
}

constexpr std::array<TrialFailure, kCount> kAll = every_value();

}  // namespace

std::string_view to_string(TrialFailure failure) {
  switch (failure) {
    case TrialFailure::none:
      return "none";
    case TrialFailure::no_accepted_candidate:
      return "no_accepted_candidate";
    case TrialFailure::keypoint_loss:
      return "keypoint_loss";
    case TrialFailure::workspace_limit:
      return "workspace_limit";
    case TrialFailure::grasp_failure:
      return "grasp_failure";
    case TrialFailure::task_not_achieved:
      return "task_not_achieved";
    case TrialFailure::not_run:
      return "not_run";
    case TrialFailure::error:
      return "error";
  }
  return "error";
}

std::span<const TrialFailure> all_trial_failures() { return kAll; }

TrialFailure parse_trial_failure(std::string_view text, const std::string& where) {
  std::string known;
  for (const TrialFailure failure : kAll) {
    if (to_string(failure) == text) return failure;
    known += (known.empty() ? "" : ", ") + std::string(to_string(failure));
  }
  throw InputError(where + ": unknown failure class '" + std::string(text) + "' (known: " + known +
                   ")");
}

}  // namespace gv2r::core
