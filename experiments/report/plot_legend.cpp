#include "experiments/report/plot_legend.hpp"

namespace gv2r::exp {
namespace {

constexpr double kSwatch = 22, kGap = 14, kCharWidth = 6.3, kRow = 16;

double entry_width(const LegendEntry& e) {
  return kSwatch + 4 + kCharWidth * static_cast<double>(e.label.size()) + kGap;
}

// Calls place(entry, x offset, row) for every entry.
template <typename Place>
int lay_out(const std::vector<LegendEntry>& entries, double width, Place place) {
  if (entries.empty()) return 0;
  double x = 0;
  int row = 0;
  for (const LegendEntry& e : entries) {
    const double w = entry_width(e);
    if (x > 0 && x + w > width) x = 0, ++row;
    place(e, x, row);
    x += w;
  }
  return row + 1;
}

}  // namespace

int legend_row_count(const std::vector<LegendEntry>& entries, double width) {
  return lay_out(entries, width, [](const LegendEntry&, double, int) {});
}

void draw_legend(SvgCanvas& svg, const std::vector<LegendEntry>& entries, double x, double y,
                 double width) {
  lay_out(entries, width, [&](const LegendEntry& e, double dx, int row) {
    const double sx = x + dx, sy = y + row * kRow;
    switch (e.swatch) {
      case LegendEntry::kLine:
        svg.line(sx, sy - 4, sx + kSwatch, sy - 4, Stroke{e.colour, 2.0, e.dashed ? "5 3" : ""});
        break;
      case LegendEntry::kBox:
        if (e.opacity < 1.0) {
          const Stroke outline{e.colour, 1.0};
          svg.rect(sx + 4, sy - 10, 12, 10, e.colour, &outline, e.opacity);
        } else {
          svg.rect(sx + 4, sy - 10, 12, 10, e.colour);
        }
        break;
      case LegendEntry::kTriangle:
        svg.raw("<path d=\"M" + svg_number(sx + 11) + " " + svg_number(sy - 10) +
                " l-5 9 h10 z\" fill=\"" + escape_xml(e.colour) + "\"/>\n");
        break;
      case LegendEntry::kDot:
        svg.circle(sx + 11, sy - 4, 4, e.colour);
        break;
    }
    svg.text(sx + kSwatch + 4, sy, e.label, 11, "start", "#222");
  });
}

}  // namespace gv2r::exp
