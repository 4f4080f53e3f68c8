#pragma once
// The charts of the experiment report, inline SVG drawn from the trial records through the
// table builder (the same numbers as the tables): the success rate per method pooled over the
// tasks, one chart per success table of the definition (per method and task when no success
// table has those axes), and the trials per outcome class as stacked bars. Each variant is drawn
// in its method's colour (chart_colours.hpp), a method's further variants in lighter shades.

#include <string>

#include "experiments/report/experiment_folder.hpp"
#include "experiments/report/html_page.hpp"
#include "experiments/report/rate_bar_chart.hpp"
#include "experiments/table_builder.hpp"

namespace gv2r::exp {

/// Whether the table's cells are success rates (neither axis a metric or the outcome class).
bool is_success_table(const TableSpec& table);

/// The success chart of a built success table: the variant axis (the rows when neither axis is
/// the variant) gives the series, the other axis the groups.
RateBarChart rate_chart_of_table(const ExperimentDefinition& definition, const BuiltTable& table,
                                 const std::string& id, const std::string& title);

/// Adds the charts (or a note when no planned trial is recorded) to the page's current section.
void add_experiment_charts(const ExperimentFolder& folder, HtmlPage& page);

}  // namespace gv2r::exp
