#include "experiments/chart_colours.hpp"

#include <array>
#include <map>
#include <set>

namespace gv2r::exp {

std::string method_colour(std::string_view method) {
  static const std::map<std::string, std::string, std::less<>> table = {
      {"genvid2robot", "#1f77b4"},    // blue
      {"rigvid_style", "#ff7f0e"},    // orange
      {"novaflow_style", "#2ca02c"},  // green
      {"rekep_style", "#d62728"},     // red
      {"null_method", "#7f7f7f"},     // grey
  };
  if (const auto it = table.find(method); it != table.end()) return it->second;
  static const std::array<const char*, 5> others = {"#9467bd", "#8c564b", "#e377c2", "#bcbd22",
                                                    "#17becf"};
  std::size_t hash = 0;
  for (const char c : method) hash = hash * 31 + static_cast<unsigned char>(c);
  return others[hash % others.size()];
}

std::string failure_class_colour(core::TrialFailure failure) {
  switch (failure) {
    case core::TrialFailure::none:
      return "#2ca02c";
    case core::TrialFailure::no_accepted_candidate:
      return "#9467bd";
    case core::TrialFailure::keypoint_loss:
      return "#ff7f0e";
    case core::TrialFailure::workspace_limit:
      return "#d62728";
    case core::TrialFailure::grasp_failure:
      return "#8c564b";
    case core::TrialFailure::task_not_achieved:
      return "#e377c2";
    case core::TrialFailure::not_run:
      return "#c7c7c7";
    case core::TrialFailure::error:
      return "#000000";
  }
  return "#7f7f7f";
}

std::string chart_fill_style(int index_within_method) {
  if (index_within_method <= 0) return "solid 0.85 border -1";
  static const std::array<int, 4> patterns = {4, 5, 6, 7};
  return "pattern " +
         std::to_string(
             patterns[static_cast<std::size_t>(index_within_method - 1) % patterns.size()]) +
         " border -1";
}

double chart_fill_opacity(int index_within_method) {
  if (index_within_method <= 0) return 1.0;
  static const std::array<double, 4> shades = {0.55, 0.3, 0.75, 0.42};
  return shades[static_cast<std::size_t>(index_within_method - 1) % shades.size()];
}

int variant_index_within_method(const ExperimentDefinition& definition, std::size_t v) {
  const Variant& variant = definition.variants.at(v);
  if (variant.name == variant.method) return 0;
  bool has_plain = false;
  int before = 0;
  for (std::size_t i = 0; i < definition.variants.size(); ++i) {
    const Variant& other = definition.variants[i];
    if (other.method != variant.method) continue;
    if (other.name == other.method)
      has_plain = true;
    else if (i < v)
      ++before;
  }
  return (has_plain ? 1 : 0) + before;
}

std::string pooled_colour(const ExperimentDefinition& definition) {
  std::set<std::string> methods;
  for (const Variant& variant : definition.variants) methods.insert(variant.method);
  return methods.size() == 1 ? method_colour(*methods.begin()) : "#444444";
}

}  // namespace gv2r::exp
