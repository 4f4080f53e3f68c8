#pragma once
// The success-rate bar chart (success_rates.png): one group of bars per task, one bar per
// variant in its method's colour (chart_colours.hpp: the same in every chart), with 95 % Wilson
// intervals as error bars, an outline at 0 % so that a 0 % bar stays visible, and a label with
// the rate and successes/trials on each bar. Drawn by gnuplot run as an external program on a
// generated script (success_rates.gp + success_rates.dat, kept beside the PNG so the chart can
// be restyled by hand).

#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "experiments/chart_options.hpp"
#include "experiments/definition.hpp"
#include "experiments/trial.hpp"

namespace gv2r::exp {

/// The gnuplot data: one block per variant (gnuplot `index`), one line per task: x, "label",
/// rate, Wilson low, high (percent; NaN without trials), successes, trials, "successes/trials".
std::string success_chart_data(const ExperimentDefinition& definition,
                               const std::vector<TrialRecord>& records);
/// The gnuplot script that draws `data_file` into `png_file`.
std::string success_chart_script(const ExperimentDefinition& definition,
                                 const std::filesystem::path& data_file,
                                 const std::filesystem::path& png_file,
                                 const ChartOptions& options);

/// Writes success_rates.{dat,gp} into `dir` and runs gnuplot to draw success_rates.png.
/// Returns true when the PNG was drawn. When gnuplot is missing or fails, writes a warning to
/// `log` and returns false: a missing chart is not an error.
bool write_success_chart(const std::filesystem::path& dir, const ExperimentDefinition& definition,
                         const std::vector<TrialRecord>& records, const ChartOptions& options,
                         std::ostream& log);

}  // namespace gv2r::exp
