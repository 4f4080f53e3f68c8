#pragma once
// Report figures of the execution: each joint's planned and executed trajectory against its
// URDF limits (the robot model the run loads), and the depth compensation's measured error
// e_d and commanded correction per camera read against +-d_max.

#include "core/kinematics/kinematic_chain.hpp"
#include "experiments/report/html_page.hpp"
#include "experiments/report/trial_folder.hpp"

namespace gv2r::exp {

/// Adds svg#fig-joint-<k> (k = 1..dof) or a note. `chain` may be null (no limits drawn).
void add_joint_plots(const TrialFolder& folder, const core::KinematicChain* chain, HtmlPage& page);

/// Adds svg#fig-depth or a note.
void add_depth_plot(const TrialFolder& folder, HtmlPage& page);

}  // namespace gv2r::exp
