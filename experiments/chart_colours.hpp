#pragma once
// The colours of the experiment charts, fixed by name so that a method (or a failure class)
// has the same colour in every chart whatever the order of the variants: GenVid2Robot is always
// blue. Several variants of one method in one chart share its colour and differ by fill
// pattern (chart_fill_pattern).

#include <string>
#include <string_view>

#include "core/pipeline/trial_failure.hpp"
#include "experiments/definition.hpp"

namespace gv2r::exp {

/// "#rrggbb" of a method (methods not in the table: a colour derived from the name, stable).
std::string method_colour(std::string_view method);
/// "#rrggbb" of a failure class (success is green).
std::string failure_class_colour(core::TrialFailure failure);
/// gnuplot fill style of the k-th variant (0-based) of one method in a chart: "solid 0.85
/// border -1" (a black outline) for the first, then hatch patterns in the method's colour.
std::string chart_fill_style(int index_within_method);
/// The same for the report's SVG charts: the fill opacity of the k-th variant of a method (1 for
/// the first, then lighter shades of the method's colour).
double chart_fill_opacity(int index_within_method);
/// Which variant of its method variant `v` of the definition is, for chart_fill_style and
/// chart_fill_opacity: 0 for the variant named after its method (the method as it is), then the
/// method's other variants in definition order.
int variant_index_within_method(const ExperimentDefinition& definition, std::size_t v);
/// The colour of bars that pool several variants: their method's when they all share one, else
/// a neutral dark grey.
std::string pooled_colour(const ExperimentDefinition& definition);

}  // namespace gv2r::exp
