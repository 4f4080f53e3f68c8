#pragma once
// Report figure: the first frame O0 with the part masks, the numbered anchors (with a legend),
// the selected grasp and the planned and executed TCP paths projected into the image through
// the observation's calibrated camera (core::Intrinsics::project, T_base_camera).

#include "experiments/report/html_page.hpp"
#include "experiments/report/trial_folder.hpp"

namespace gv2r::exp {

/// Adds the figure (svg#fig-observation) or notes saying what is missing.
void add_observation_figure(const TrialFolder& folder, HtmlPage& page);

/// "#rrggbb" of core::part_colour(part) (the anchor overlay's colours).
std::string part_colour_hex(const std::string& part);

}  // namespace gv2r::exp
