#pragma once
// Runs gnuplot (an external program, experiments.gnuplot) on a generated chart script, and the
// quoting the scripts need. A missing or failing gnuplot is a warning, never an error.

#include <filesystem>
#include <ostream>
#include <string>

#include "experiments/success_chart.hpp"

namespace gv2r::exp {

/// A gnuplot double-quoted string.
std::string gnuplot_quote(const std::string& text);

/// The opening lines of a chart script: where it comes from, the PNG terminal at the options'
/// size, and the output file.
std::string gnuplot_png_header(const std::filesystem::path& png_file, const ChartOptions& options);

/// Runs `options.gnuplot` on `dir`/`script` (in `dir`, so relative names work there and when
/// rerun by hand) and returns true when it drew `dir`/`png`; else writes a warning to `log`.
bool run_gnuplot(const std::filesystem::path& dir, const std::string& script,
                 const std::string& png, const ChartOptions& options, std::ostream& log);

}  // namespace gv2r::exp
