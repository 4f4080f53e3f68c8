#include "experiments/chart_options.hpp"

#include "core/common/error.hpp"

namespace gv2r::exp {

ChartOptions ChartOptions::from_config(const core::Config& config) {
  ChartOptions options;
  // `--set experiments.gnuplot=` (an empty YAML value) means no chart, like "".
  const bool no_program = config.root()["experiments"]["gnuplot"].IsNull();
  options.gnuplot = no_program ? "" : config.get<std::string>("experiments.gnuplot");
  options.width_px = config.get<int>("experiments.chart_width_px");
  options.height_px = config.get<int>("experiments.chart_height_px");
  core::require_input(options.width_px > 0 && options.height_px > 0,
                      "config: experiments.chart_width_px and chart_height_px must be positive");
  return options;
}

}  // namespace gv2r::exp
