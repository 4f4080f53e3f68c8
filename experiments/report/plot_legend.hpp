#pragma once
// The legend row(s) of the report's plots: a swatch (line, dashed line, box or triangle) and
// a label per entry, laid out left to right and wrapped to the available width.

#include <string>
#include <vector>

#include "experiments/report/svg_canvas.hpp"

namespace gv2r::exp {

struct LegendEntry {
  enum Swatch { kLine, kBox, kTriangle, kDot };
  std::string label;
  std::string colour;
  bool dashed = false;
  Swatch swatch = kLine;
  double opacity = 1.0;  ///< of a box's fill
};

/// Rows the entries take within `width` (0 for no entry).
int legend_row_count(const std::vector<LegendEntry>& entries, double width);

/// Draws the entries from (x, y) (the first row's text baseline), 16 units per row.
void draw_legend(SvgCanvas& svg, const std::vector<LegendEntry>& entries, double x, double y,
                 double width);

}  // namespace gv2r::exp
