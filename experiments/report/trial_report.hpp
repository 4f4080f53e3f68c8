#pragma once
// The trial report (`genvid2robot report DIR`): one self-contained HTML file, openable from
// disk with no network and no script, that shows what happened in a trial folder: the
// outcome, the first frame with masks, anchors, grasp and TCP paths, a contact sheet of the
// candidates, the per-frame verification of each candidate, the recovered (and, in the twin,
// true) object motion, the executed TCP and joint trajectories against the limits and the
// depth compensation, and the execution as film strips of its videos. Figures are inline SVG
// drawn here; images are PNG data URIs. A figure whose data the folder lacks is replaced by a
// visible note saying what is missing.

#include <filesystem>
#include <string>

#include "core/kinematics/kinematic_chain.hpp"
#include "experiments/report/trial_folder.hpp"

namespace gv2r::exp {

/// The whole HTML document. `chain` (the robot model, for the joint limits) may be null.
std::string render_trial_report(const TrialFolder& folder, const core::KinematicChain* chain);

/// Reads `trial_dir` and writes the report to `out` (empty: trial_dir/report.html), with the
/// joint limits of `urdf` (empty: the project's RM75 model; the TCP of trial.json's
/// configuration). Returns the path written. Throws InputError when `trial_dir` is not a trial
/// folder (read_trial_folder) or `out` cannot be written.
std::filesystem::path write_trial_report(const std::filesystem::path& trial_dir,
                                         const std::filesystem::path& out = {},
                                         const std::filesystem::path& urdf = {});

}  // namespace gv2r::exp
