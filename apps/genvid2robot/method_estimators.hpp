#pragma once
// Method name (docs/architecture.md) -> its motion estimator (Phases 1-3). Everything after the
// estimator (grasp source, IK checker, execution) is shared by all methods, as in the paper.

#include <memory>
#include <string>

#include "core/pipeline/motion_estimator.hpp"

namespace gv2r::app {

/// Throws core::InputError "--method <name>: unknown method (known: ...)".
std::unique_ptr<core::MotionEstimator> make_method_estimator(const std::string& method);
/// "genvid2robot | rigvid_style | ..." for --help.
std::string method_names_help();

}  // namespace gv2r::app
