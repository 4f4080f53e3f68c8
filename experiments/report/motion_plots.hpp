#pragma once
// Report figures of motion: the object motion recovered from the selected candidate (the
// displacement of the anchors' centroid and the rotation angle of dT_base per video frame),
// overlaid where the twin's stand-in has it with its true motion, labelled "ground truth
// (evaluation only)"; and the executed TCP (trial.json execution.control) against the
// planned one (plan.json tcp_trajectory at joint_trajectory.waypoint_time_s).

#include "experiments/report/html_page.hpp"
#include "experiments/report/trial_folder.hpp"

namespace gv2r::exp {

/// Adds svg#fig-motion-translation and svg#fig-motion-rotation, or notes.
void add_object_motion_plots(const TrialFolder& folder, HtmlPage& page);

/// Adds svg#fig-tcp, or a note.
void add_tcp_plot(const TrialFolder& folder, HtmlPage& page);

}  // namespace gv2r::exp
