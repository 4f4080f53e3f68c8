#pragma once
// Non-overlapping placement of short labels (anchor numbers) next to their points: each label
// takes the first position on rings of growing radius around its point that overlaps no
// label placed before and no point; a label placed away from its point gets a leader line.

#include <string>
#include <vector>

namespace gv2r::exp {

struct LabelBox {
  double x = 0, y = 0, w = 0, h = 0;  ///< top-left corner and size
  bool overlaps(const LabelBox& o) const {
    return x < o.x + o.w && o.x < x + w && y < o.y + o.h && o.y < y + h;
  }
};

struct PlacedLabel {
  LabelBox box;
  bool leader = false;  ///< placed beyond the first ring: draw a line to the point
};

/// Places a label of size (w[i], h) for every point (px[i], py[i]) inside [0, width] x
/// [0, height]; points are avoided within `point_radius`.
std::vector<PlacedLabel> place_labels(const std::vector<double>& px, const std::vector<double>& py,
                                      const std::vector<double>& w, double h, double point_radius,
                                      double width, double height);

}  // namespace gv2r::exp
