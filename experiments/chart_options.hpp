#pragma once
// How the experiment charts are drawn: the `experiments` config section's gnuplot,
// chart_width_px and chart_height_px (assets/config/default.yaml).

#include <string>

#include "core/config/config.hpp"

namespace gv2r::exp {

struct ChartOptions {
  std::string gnuplot = "gnuplot";  // program name or path; empty = no chart
  int width_px = 960;
  int height_px = 540;

  /// Reads experiments.gnuplot (an empty value = no chart), chart_width_px and chart_height_px;
  /// throws core::InputError for a size that is not positive.
  static ChartOptions from_config(const core::Config& config);
  bool operator==(const ChartOptions&) const = default;
};

}  // namespace gv2r::exp
