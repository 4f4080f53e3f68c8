#include "experiments/failure_class.hpp"

#include "core/common/error.hpp"

namespace gv2r::exp {

std::string_view to_string(FailureClass failure) {
  switch (failure) {
    case FailureClass::none:
      return "none";
    case FailureClass::no_accepted_candidate:
      return "no_accepted_candidate";
    case FailureClass::keypoint_loss:
      return "keypoint_loss";
    case FailureClass::workspace_limit:
      return "workspace_limit";
    case FailureClass::grasp_failure:
      return "grasp_failure";
    case FailureClass::task_not_achieved:
      return "task_not_achieved";
    case FailureClass::not_run:
      return "not_run";
    case FailureClass::error:
      return "error";
  }
  return "error";
}

const std::vector<FailureClass>& all_failure_classes() {
  static const std::vector<FailureClass> classes = {
      FailureClass::none,          FailureClass::no_accepted_candidate,
      FailureClass::keypoint_loss, FailureClass::workspace_limit,
      FailureClass::grasp_failure, FailureClass::task_not_achieved,
      FailureClass::not_run,       FailureClass::error};
  return classes;
}

FailureClass parse_failure_class(std::string_view text, const std::string& where) {
  for (const FailureClass failure : all_failure_classes())
    if (to_string(failure) == text) return failure;
  throw core::InputError(where + ": unknown failure class '" + std::string(text) + "'");
}

}  // namespace gv2r::exp
