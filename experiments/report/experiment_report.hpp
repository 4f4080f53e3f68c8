#pragma once
// The experiment report (`genvid2robot report DIR` on an experiment output folder, and the end of
// `genvid2robot experiment`): one self-contained HTML file, openable from disk with no network
// and no script: the experiment (name, description, variants and their configuration, how many
// of the planned trials are recorded), every table of the definition built from trials.csv, the
// success-rate and outcome-class charts as inline SVG, and per recorded trial a link to its own
// report.html (relative, so the folder can be moved) or a note saying why there is none.
// Missing data (no trial yet, an empty table) is a visible note.

#include <filesystem>
#include <ostream>
#include <string>

#include "experiments/report/experiment_folder.hpp"

namespace gv2r::exp {

/// The whole HTML document; trial folders are linked through `link_base` (the experiment folder
/// relative to the report's folder, "." when the report is in it).
std::string render_experiment_report(const ExperimentFolder& folder,
                                     const std::filesystem::path& link_base = ".");

struct ExperimentReportOptions {
  std::filesystem::path out;   ///< empty: DIR/report.html
  bool trial_reports = false;  ///< first write the report of every trial folder with a trial.json
  std::filesystem::path urdf;  ///< for the trial reports (empty: the project's model)
};

/// Reads the experiment folder `dir` (read_experiment_folder), writes the trial reports when
/// asked (a trial folder whose report fails is a warning in `log`) and the experiment report.
/// Returns the path written. Throws core::InputError when `dir` is not an experiment folder or
/// the report cannot be written.
std::filesystem::path write_experiment_report(const std::filesystem::path& dir,
                                              const ExperimentReportOptions& options,
                                              std::ostream& log);

}  // namespace gv2r::exp
