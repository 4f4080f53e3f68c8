#pragma once
// Renders a built table as Markdown (for reading), LaTeX booktabs (like the paper's tables)
// and long-format CSV (one line per cell, for scripts).

#include <string>

#include "experiments/definition.hpp"
#include "experiments/table_builder.hpp"

namespace gv2r::exp {

/// Cell text. Success: "90% (18/20) [70, 97]" (rate, successes/trials, 95 % Wilson interval
/// in %); percentages "72.4%"; means "3.4 px"; times "0.204 s"; failure counts "8"; "–" when
/// no trial measured it.
std::string format_cell_markdown(const TableCell& cell);
/// Same for LaTeX: "90\% {\scriptsize(18/20; 70--97)}", bold as \textbf{...}.
std::string format_cell_latex(const TableCell& cell);

/// A Markdown section: title, description, the table, a note on what the cells mean and how
/// many planned trials were present, and the paper's values when the definition has them.
std::string render_markdown(const ExperimentDefinition& definition, const BuiltTable& table);
/// A complete LaTeX table environment (needs \usepackage{booktabs}).
std::string render_latex(const ExperimentDefinition& definition, const BuiltTable& table);
/// Long format: table,row,column,metric,n,count,value,ci95_low,ci95_high,text
/// (value and interval as fractions for rates; "count" metric for failure cells).
std::string render_csv(const BuiltTable& table);

/// Escapes LaTeX special characters (\ & % $ # _ { } ~ ^).
std::string latex_escape(const std::string& text);

}  // namespace gv2r::exp
