#include "experiments/report/label_placement.hpp"

#include <cmath>

namespace gv2r::exp {

std::vector<PlacedLabel> place_labels(const std::vector<double>& px, const std::vector<double>& py,
                                      const std::vector<double>& w, double h, double point_radius,
                                      double width, double height) {
  std::vector<LabelBox> points;
  for (size_t i = 0; i < px.size(); ++i)
    points.push_back(
        {px[i] - point_radius, py[i] - point_radius, 2 * point_radius, 2 * point_radius});
  std::vector<LabelBox> placed;
  std::vector<PlacedLabel> out;
  const double first_ring = point_radius + 0.5 * h + 1;
  for (size_t i = 0; i < px.size(); ++i) {
    PlacedLabel best;
    bool found = false;
    for (int ring = 0; ring < 8 && !found; ++ring) {
      const double r = first_ring + ring * (0.8 * h);
      const int directions = 8 + 4 * ring;
      for (int d = 0; d < directions && !found; ++d) {
        const double a = -M_PI / 4 + 2 * M_PI * d / directions;  // up-right first
        const double cx = px[i] + (r + 0.5 * w[i] - 0.5 * h) * std::cos(a);
        const double cy = py[i] + r * std::sin(a);
        LabelBox box{cx - 0.5 * w[i], cy - 0.5 * h, w[i], h};
        if (box.x < 0 || box.y < 0 || box.x + box.w > width || box.y + box.h > height) continue;
        bool free = true;
        for (const LabelBox& o : placed) free = free && !box.overlaps(o);
        for (const LabelBox& o : points) free = free && !box.overlaps(o);
        if (!free) continue;
        best = {box, ring > 0};
        found = true;
      }
    }
    if (!found)  // crowded beyond every ring: on top-right, with a leader line
      best = {{px[i] + point_radius, py[i] - point_radius - h, w[i], h}, true};
    placed.push_back(best.box);
    out.push_back(best);
  }
  return out;
}

}  // namespace gv2r::exp
