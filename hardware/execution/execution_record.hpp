#pragma once
// The executed trajectory in trial.json (docs/architecture.md "trial.json"): what the executor
// streamed at every control sample, the joint state it read and what the depth measurement
// found at every camera read.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "hardware/execution/executor.hpp"

namespace gv2r::hw {

/// trial.json "execution": {"completed", "follow_duration_s", "samples" (camera measurements),
/// "control_period_s", "follow_start_s", "joint_names", "control": [{"t", "phase", "q": [dof],
/// "T_base_tcp": [16]}], "joint_states": [the same fields, q measured], "measurements": [{"t",
/// "measured", "depth_error_mm", "correction_mm", "anchors_used"}]}. Control times are seconds
/// since the end of the move to the pre-grasp; measurement times are trajectory time (control time
/// - follow_start_s). Radians, metres; numbers rounded to 1e-6.
nlohmann::json execution_to_json(const ExecutionResult& execution,
                                 const std::vector<std::string>& joint_names);

}  // namespace gv2r::hw
