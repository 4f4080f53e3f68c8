#pragma once
// Report figure: the execution as film strips, evenly spaced frames of the videos a run writes
// into its trial folder: execution.mp4 (the camera the pipeline reads, with the depth
// measurement of each follow-phase frame drawn) and, in the twin, execution_witness.mp4 (a
// third-person camera the pipeline never sees). Each strip links its video file.

#include "experiments/report/html_page.hpp"
#include "experiments/report/trial_folder.hpp"

namespace gv2r::exp {

/// Frames shown per video.
inline constexpr int kFilmFrames = 8;

/// Adds div#fig-film-execution and div#fig-film-witness (when their videos exist) or notes.
void add_execution_films(const TrialFolder& folder, HtmlPage& page);

}  // namespace gv2r::exp
