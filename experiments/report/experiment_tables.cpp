#include "experiments/report/experiment_tables.hpp"

#include "experiments/report/svg_canvas.hpp"
#include "experiments/table_render.hpp"

namespace gv2r::exp {
namespace {

std::string header_row(const BuiltTable& table) {
  std::string row = "<tr><th>" + escape_xml(row_header(table.spec.rows)) + "</th>";
  for (const std::string& label : table.column_labels) row += "<th>" + escape_xml(label) + "</th>";
  return row + "</tr>\n";
}

std::string cell_markup(const TableCell& cell) {
  TableCell plain = cell;
  plain.bold = false;
  const std::string text = escape_xml(format_cell_markdown(plain));
  return cell.bold ? "<td class=\"num best\"><strong>" + text + "</strong></td>"
                   : "<td class=\"num\">" + text + "</td>";
}

// The paper's values in the table's layout (rows the paper has), or empty.
std::string paper_table(const BuiltTable& table) {
  const auto& paper = table.spec.paper_values;
  if (paper.empty()) return "";
  std::string t = "<table class=\"paper\">" + header_row(table);
  for (std::size_t r = 0; r < table.row_ids.size(); ++r) {
    const auto row = paper.find(table.row_ids[r]);
    if (row == paper.end()) continue;
    t += "<tr><th>" + escape_xml(table.row_labels[r]) + "</th>";
    for (const std::string& column : table.column_ids) {
      const auto cell = row->second.find(column);
      t += "<td class=\"num\">" + (cell == row->second.end() ? "" : escape_xml(cell->second)) +
           "</td>";
    }
    t += "</tr>\n";
  }
  return t + "</table>\n";
}

std::string trials_note(const BuiltTable& table) {
  std::string note = std::to_string(table.trials_used) + " of " +
                     std::to_string(table.trials_planned) + " planned trials";
  if (table.trials_used < table.trials_planned) note += " (incomplete run)";
  note +=
      ". Success cells: rate (successes/trials) [95 % Wilson score interval, %]; other cells: "
      "mean over the trials that measured the value";
  if (table.spec.rows == TableAxis::failure || table.spec.columns == TableAxis::failure)
    note += "; outcome cells: number of trials";
  return note + "; bold: best of its column (row for metric rows); –: no trial measured it.";
}

}  // namespace

std::string html_built_table(const BuiltTable& table) {
  std::string t = "<table id=\"table-" + escape_xml(table.spec.name) + "\">" + header_row(table);
  for (std::size_t r = 0; r < table.row_ids.size(); ++r) {
    t += "<tr><th>" + escape_xml(table.row_labels[r]) + "</th>";
    for (const TableCell& cell : table.cells[r]) t += cell_markup(cell);
    t += "</tr>\n";
  }
  return t + "</table>\n";
}

void add_experiment_tables(const ExperimentFolder& folder, HtmlPage& page) {
  const ExperimentDefinition& definition = folder.definition;
  if (definition.tables.empty()) page.missing("The definition has no table.");
  for (const TableSpec& spec : definition.tables) {
    const BuiltTable table = build_table(definition, spec, folder.records);
    page.raw("<h3>" + escape_xml(spec.caption.empty() ? spec.name : spec.caption) +
             " <span class=\"small\">(table " + escape_xml(spec.name) + ")</span></h3>\n");
    if (table.row_ids.empty() || table.column_ids.empty()) {
      page.missing("Table " + spec.name + " has no row or no column.");
      continue;
    }
    page.raw(html_built_table(table));
    if (table.trials_used == 0)
      page.missing("No planned trial of table " + spec.name +
                   " is in trials.csv yet: every cell is –.");
    page.raw("<p class=\"small\">" + escape_xml(trials_note(table)) + "</p>\n");
    if (const std::string paper = paper_table(table); !paper.empty())
      page.raw("<p class=\"small\">The paper (real robot):</p>\n" + paper);
  }
}

}  // namespace gv2r::exp
