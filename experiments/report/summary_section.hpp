#pragma once
// Report section: the trial's outcome at a glance (task, method, seed, outcome and failure
// class, task check, motion and execution errors, candidate counts) and two bar charts: the
// time per module and each estimated candidate's valid-frame ratio r_valid against eta_v.

#include "experiments/report/html_page.hpp"
#include "experiments/report/trial_folder.hpp"

namespace gv2r::exp {

/// Adds the summary table, svg#fig-timings and svg#fig-rvalid (or notes).
void add_summary_section(const TrialFolder& folder, HtmlPage& page);

}  // namespace gv2r::exp
