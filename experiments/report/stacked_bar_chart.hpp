#pragma once
// A stacked bar chart of counts as inline SVG: one bar per category (labelled on two lines) whose
// segments, bottom up, count the items of each class (in the class's colour, the count written
// inside a segment tall enough for it), "n=<total>" above the bar and a legend of the classes. A
// bar with no item is written "n=0" on the axis.

#include <string>
#include <vector>

namespace gv2r::exp {

struct StackClass {
  std::string label;
  std::string colour;
};

struct StackedBar {
  std::string label;        ///< under the bar
  std::string sublabel;     ///< a second line under it (may be empty)
  std::vector<int> counts;  ///< one per class
};

struct StackedBarChart {
  std::string id;
  std::string title;
  std::string y_label = "Trials";
  std::vector<StackClass> classes;
  std::vector<StackedBar> bars;
  double height = 320;  ///< the width follows from the number of bars (at least 560)
};

std::string render_stacked_bar_chart(const StackedBarChart& chart);

}  // namespace gv2r::exp
