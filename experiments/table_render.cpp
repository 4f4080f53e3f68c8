#include "experiments/table_render.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>

#include "experiments/paper_reference.hpp"

namespace gv2r::exp {
namespace {

std::string fixed(double value, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.*f", decimals, value);
  return buffer;
}

std::string significant(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.4g", value);
  return buffer;
}

std::string number(double value) {
  if (std::isnan(value)) return "";
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, result.ptr);
}

std::string with_unit(const std::string& text, const std::string& unit) {
  return unit.empty() ? text : text + " " + unit;
}

// The value without decoration, "%" written as `percent`.
std::string plain_value(const TableCell& cell, const std::string& percent) {
  const MetricInfo& metric = *cell.metric;
  const double v = cell.value.value;
  if (metric.percent) return fixed(100.0 * v, metric.decimals) + percent;
  if (metric.decimals < 0) return with_unit(significant(v), metric.unit);
  return with_unit(fixed(v, metric.decimals), metric.unit);
}

std::string count_text(const MetricValue& value) {
  return fixed(value.count, 0) + "/" + std::to_string(value.n);
}

std::string csv_quote(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (const char c : text) {
    if (c == '"') quoted += '"';
    quoted += c;
  }
  return quoted + "\"";
}

std::string markdown_escape(const std::string& text) {
  std::string escaped;
  for (const char c : text) {
    if (c == '|') escaped += '\\';
    escaped += c;
  }
  return escaped;
}

}  // namespace

std::string format_cell_markdown(const TableCell& cell) {
  if (!cell.value.has_value) return "–";
  std::string text;
  if (!cell.metric) {
    text = fixed(cell.value.count, 0);
  } else {
    text = plain_value(cell, "%");
    if (cell.metric->aggregation == Aggregation::success_rate)
      text += " (" + count_text(cell.value) + ") [" + fixed(100.0 * cell.value.ci_low, 0) + ", " +
              fixed(100.0 * cell.value.ci_high, 0) + "]";
  }
  return cell.bold ? "**" + text + "**" : text;
}

std::string format_cell_latex(const TableCell& cell) {
  if (!cell.value.has_value) return "--";
  std::string text;
  std::string detail;
  if (!cell.metric) {
    text = fixed(cell.value.count, 0);
  } else {
    text = plain_value(cell, "\\%");
    if (cell.metric->aggregation == Aggregation::success_rate)
      detail = " {\\scriptsize(" + count_text(cell.value) + "; " +
               fixed(100.0 * cell.value.ci_low, 0) + "--" + fixed(100.0 * cell.value.ci_high, 0) +
               ")}";
  }
  return (cell.bold ? "\\textbf{" + text + "}" : text) + detail;
}

std::string latex_escape(const std::string& text) {
  std::string escaped;
  for (const char c : text) {
    switch (c) {
      case '\\':
        escaped += "\\textbackslash{}";
        break;
      case '~':
        escaped += "\\textasciitilde{}";
        break;
      case '^':
        escaped += "\\textasciicircum{}";
        break;
      case '&':
      case '%':
      case '$':
      case '#':
      case '_':
      case '{':
      case '}':
        escaped += '\\';
        escaped += c;
        break;
      default:
        escaped += c;
    }
  }
  return escaped;
}

std::string render_markdown(const ExperimentDefinition& definition, const BuiltTable& table) {
  const TableSpec& spec = table.spec;
  std::string md = "## " + (spec.caption.empty() ? spec.name : spec.caption) + "\n\n";
  md += "Experiment `" + definition.name + "`, table `" + spec.name + "`";
  if (!definition.paper.empty())
    md += "; reproduces the paper's " + plain_paper_reference(definition.paper);
  md += ".";
  if (!definition.description.empty()) md += " " + definition.description;
  md += "\n\n";

  auto header = [&](std::string& out) {
    out += "| " + row_header(spec.rows) + " |";
    for (const auto& label : table.column_labels) {
      out += ' ';
      out += markdown_escape(label);
      out += " |";
    }
    out += "\n|---|";
    for (std::size_t c = 0; c < table.column_labels.size(); ++c) out += ":-:|";
    out += "\n";
  };
  header(md);
  for (std::size_t r = 0; r < table.row_ids.size(); ++r) {
    md += "| " + markdown_escape(table.row_labels[r]) + " |";
    for (const auto& cell : table.cells[r]) {
      md += ' ';
      md += format_cell_markdown(cell);
      md += " |";
    }
    md += "\n";
  }
  md += '\n';
  md += std::to_string(table.trials_used) + " of " + std::to_string(table.trials_planned) +
        " planned trials in trials.csv";
  if (table.trials_used < table.trials_planned) md += " (incomplete run)";
  md +=
      ". Success cells: rate (successes/trials) [95 % Wilson score interval, %]; other cells: "
      "mean over the trials that measured the value";
  if (spec.rows == TableAxis::failure || spec.columns == TableAxis::failure)
    md += "; outcome cells: number of trials";
  md += ".\n";

  if (!spec.paper_values.empty()) {
    md += "\nThe paper (real robot):\n\n";
    header(md);
    for (std::size_t r = 0; r < table.row_ids.size(); ++r) {
      const auto row = spec.paper_values.find(table.row_ids[r]);
      if (row == spec.paper_values.end()) continue;
      md += "| " + markdown_escape(table.row_labels[r]) + " |";
      for (const auto& column_id : table.column_ids) {
        const auto cell = row->second.find(column_id);
        md += ' ';
        if (cell != row->second.end()) md += markdown_escape(cell->second);
        md += " |";
      }
      md += "\n";
    }
  }
  return md;
}

std::string render_latex(const ExperimentDefinition& definition, const BuiltTable& table) {
  const TableSpec& spec = table.spec;
  std::string tex = "% Generated by genvid2robot from trials.csv of experiment '" +
                    definition.name + "' (" + std::to_string(table.trials_used) + " of " +
                    std::to_string(table.trials_planned) +
                    " planned trials); regenerate with `genvid2robot tables DIR`.\n";
  tex += "\\begin{table}[!t]\n  \\centering\n";
  tex += "  \\caption{" + latex_escape(spec.caption.empty() ? spec.name : spec.caption) + "}\n";
  tex += "  \\label{tab:" + definition.name + "_" + spec.name + "}\n";
  tex += "  \\begin{tabular}{l" + std::string(table.column_ids.size(), 'c') + "}\n";
  tex += "    \\toprule\n    \\textbf{" + latex_escape(row_header(spec.rows)) + "}";
  for (const auto& label : table.column_labels) tex += " & \\textbf{" + latex_escape(label) + "}";
  tex += " \\\\\n    \\midrule\n";
  for (std::size_t r = 0; r < table.row_ids.size(); ++r) {
    if (table.row_ids[r] == kTotalId) tex += "    \\midrule\n";
    tex += "    " + latex_escape(table.row_labels[r]);
    for (const auto& cell : table.cells[r]) tex += " & " + format_cell_latex(cell);
    tex += " \\\\\n";
  }
  tex += "    \\bottomrule\n  \\end{tabular}\n\\end{table}\n";
  return tex;
}

std::string render_csv(const BuiltTable& table) {
  std::string csv = "table,row,column,metric,n,count,value,ci95_low,ci95_high,text\n";
  for (std::size_t r = 0; r < table.row_ids.size(); ++r) {
    for (std::size_t c = 0; c < table.column_ids.size(); ++c) {
      const TableCell& cell = table.cells[r][c];
      TableCell plain = cell;
      plain.bold = false;
      const bool rate = cell.metric && cell.metric->aggregation != Aggregation::mean;
      const bool counted = !cell.metric || rate;
      csv += table.spec.name + "," + table.row_ids[r] + "," + table.column_ids[c] + "," +
             (cell.metric ? cell.metric->id : std::string("count")) + "," +
             std::to_string(cell.value.n) + "," + (counted ? number(cell.value.count) : "") + "," +
             (cell.value.has_value ? number(cell.value.value) : "") + "," +
             number(cell.value.ci_low) + "," + number(cell.value.ci_high) + "," +
             csv_quote(format_cell_markdown(plain)) + "\n";
    }
  }
  return csv;
}

}  // namespace gv2r::exp
