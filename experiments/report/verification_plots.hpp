#pragma once
// Report figures per verified candidate (result.json frames): the reprojection error e(t)
// against eps_max and eps_mean (scaled to the image width), the RANSAC inliers and visible
// anchors over time against the survival bound, and the invalid frames with their fault and
// reason. An invalid frame has no e (null in result.json): it is a gap in the line and a
// marker under the axis, never a zero.

#include "experiments/report/html_page.hpp"
#include "experiments/report/trial_folder.hpp"

namespace gv2r::exp {

/// Adds svg#fig-error-<name> and svg#fig-inliers-<name> per estimated candidate, or notes.
void add_verification_plots(const TrialFolder& folder, HtmlPage& page);

/// Colour of a frame fault's markers ("lost_anchors", "reprojection", ...).
std::string fault_colour(const std::string& fault);

}  // namespace gv2r::exp
