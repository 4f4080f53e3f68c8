#pragma once
// Report figure: a contact sheet of every drawn candidate: its first and last frame, the
// semantic screen's verdict, the verification's acceptance or reject reason and the terms of
// its score C_n (result.json), the selected one framed.

#include "experiments/report/html_page.hpp"
#include "experiments/report/trial_folder.hpp"

namespace gv2r::exp {

/// Adds div#fig-candidates (one card per trial.json candidate) or a note.
void add_candidate_sheet(const TrialFolder& folder, HtmlPage& page);

}  // namespace gv2r::exp
