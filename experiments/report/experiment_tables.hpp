#pragma once
// The tables of the experiment report: every table of the definition built from the trial
// records (table_builder.hpp) as an HTML table with the cells of the Markdown tables
// (format_cell_markdown), the best cells bold, and the paper's values beside it when the
// definition has them.

#include <string>

#include "experiments/report/experiment_folder.hpp"
#include "experiments/report/html_page.hpp"
#include "experiments/table_builder.hpp"

namespace gv2r::exp {

/// <table id="table-<name>">: a header row (the row axis' name, the column labels) and a row per
/// row label; cells as in the Markdown table, a bold-best cell as <td class="num"><strong>.
std::string html_built_table(const BuiltTable& table);

/// Adds, per table of the definition, its caption, the table and how many planned trials fed
/// it; a visible note when no trial did or the table has no row.
void add_experiment_tables(const ExperimentFolder& folder, HtmlPage& page);

}  // namespace gv2r::exp
