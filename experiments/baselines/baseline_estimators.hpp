#pragma once
// Lookup of the reproduced-style baselines' motion estimators (Phases 1-3) by method name
// (docs/architecture.md: rigvid_style, novaflow_style, rekep_style). Each returns a core::VerifyRun
// like run_verify, so everything after it (grasp source, IK checker, execution) is shared with
// GenVid2Robot. The factories themselves are in rigvid_style.hpp, novaflow_style.hpp and
// rekep_style.hpp.

#include <memory>
#include <string>
#include <vector>

#include "core/pipeline/motion_estimator.hpp"

namespace gv2r::exp {

/// A new estimator for a baseline method name. Throws core::InputError "unknown baseline
/// method '<name>' (valid: novaflow_style, rekep_style, rigvid_style)" for any other name.
std::unique_ptr<core::MotionEstimator> make_baseline_estimator(const std::string& method);

/// The baseline method names, sorted.
std::vector<std::string> baseline_method_names();

/// True when `method` is one of baseline_method_names().
bool is_baseline_method(const std::string& method);

}  // namespace gv2r::exp
