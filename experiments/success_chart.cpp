#include "experiments/success_chart.hpp"

#include <cstdio>
#include <fstream>

#include "experiments/chart_colours.hpp"
#include "experiments/gnuplot_runner.hpp"
#include "experiments/metrics.hpp"
#include "experiments/trial_plan.hpp"

namespace gv2r::exp {
namespace {

std::string number(const char* pattern, double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), pattern, value);
  return buffer;
}

// The success rate of one variant on one task (planned trials only), Wilson interval included.
MetricValue success_rate(const ExperimentDefinition& definition,
                         const std::vector<TrialRecord>& records, const std::string& variant,
                         const std::string& task) {
  std::vector<const TrialRecord*> selected;
  for (const auto& record : records)
    if (record.variant == variant && record.task == task && is_planned(definition, record.id()))
      selected.push_back(&record);
  return aggregate_metric(*find_metric("success"), selected);
}

}  // namespace

std::string success_chart_data(const ExperimentDefinition& definition,
                               const std::vector<TrialRecord>& records) {
  TableSpec labels;  // default labels
  std::string data =
      "# One block per variant (gnuplot index = variant order); per task: x, label, success rate "
      "%, 95 % Wilson interval low and high %, successes, trials, \"successes/trials\"\n";
  for (std::size_t v = 0; v < definition.variants.size(); ++v) {
    const Variant& variant = definition.variants[v];
    data += (v ? "\n\n" : "") + std::string("# variant ") + variant.name + " (method " +
            variant.method + ")\n";
    for (std::size_t t = 0; t < definition.tasks.size(); ++t) {
      const std::string& task = definition.tasks[t];
      const MetricValue rate = success_rate(definition, records, variant.name, task);
      const int successes = static_cast<int>(rate.count), trials = rate.n;
      data += std::to_string(t) + " " +
              gnuplot_quote(axis_entry_label(definition, labels, TableAxis::task, task));
      if (rate.has_value)
        for (const double fraction : {rate.value, rate.ci_low, rate.ci_high}) {
          data += ' ';
          data += number("%.2f", 100.0 * fraction);
        }
      else
        data += " NaN NaN NaN";
      const std::string count = std::to_string(successes) + "/" + std::to_string(trials);
      data += ' ';
      data += std::to_string(successes) + ' ' + std::to_string(trials) + " \"" + count + "\"\n";
    }
  }
  return data;
}

std::string success_chart_script(const ExperimentDefinition& definition,
                                 const std::filesystem::path& data_file,
                                 const std::filesystem::path& png_file,
                                 const ChartOptions& options) {
  std::string gp = gnuplot_png_header(png_file, options);
  gp += "set title " +
        gnuplot_quote("Success rate per task (" + definition.name +
                      "), 95 % Wilson intervals, label: successes/trials") +
        "\n";
  gp += "set ylabel \"Success rate (%)\"\nset yrange [0:119]\nset ytics 0,20,100\n";
  gp += "set grid ytics\nset key outside right top\nset datafile missing \"NaN\"\n";
  // One cluster per task at x = 0 .. tasks-1, the variants side by side within it.
  std::string xtics = "set xtics (";
  for (std::size_t t = 0; t < definition.tasks.size(); ++t)
    xtics += (t ? ", " : "") +
             gnuplot_quote(
                 axis_entry_label(definition, TableSpec{}, TableAxis::task, definition.tasks[t])) +
             " " + std::to_string(t);
  gp += xtics + ")\n";
  gp += "set xrange [-0.6:" + number("%.1f", static_cast<double>(definition.tasks.size()) - 0.4) +
        "]\n";
  const double count = static_cast<double>(definition.variants.size());
  const double width = 0.8 / std::max(1.0, count);
  gp += "bar_width = " + number("%.4f", width) + "\n";
  gp += "plot ";
  // The variant named after its method (the method as it is) is solid, its ablations hatched.
  for (std::size_t v = 0; v < definition.variants.size(); ++v) {
    const Variant& variant = definition.variants[v];
    const std::string colour = gnuplot_quote(method_colour(variant.method));
    const std::string fill = chart_fill_style(variant_index_within_method(definition, v));
    const std::string source = (v == 0 ? gnuplot_quote(data_file.string()) : std::string("''")) +
                               " index " + std::to_string(v);
    const std::string x =
        "($1 + " + number("%.4f", (static_cast<double>(v) - (count - 1) / 2) * width) + ")";
    // The bar, its Wilson interval, an outline at 0 % (a 0 % bar stays visible) and the label.
    gp += source + " using " + x + ":3:(bar_width) with boxes lc rgb " + colour + " fs " + fill +
          " title " + gnuplot_quote(variant.display_label()) + ", \\\n     ";
    gp += "'' index " + std::to_string(v) + " using " + x +
          ":3:4:5 with yerrorbars lc rgb \"#000000\" pt -1 notitle, \\\n     ";
    gp += "'' index " + std::to_string(v) + " using " + x +
          ":($3 == 0 ? 1.0 : 1/0):(bar_width) with boxes lc rgb " + colour +
          " lw 2 fs empty border lc rgb " + colour + " notitle, \\\n     ";
    gp += "'' index " + std::to_string(v) + " using " + x +
          ":($5 + 2):(sprintf(\"%.0f%%\\n%s\", $3, stringcolumn(8))) with labels center "
          "offset 0,0.8 font \",8\" notitle";
    gp += v + 1 < definition.variants.size() ? ", \\\n     " : "\n";
  }
  return gp;
}

bool write_success_chart(const std::filesystem::path& dir, const ExperimentDefinition& definition,
                         const std::vector<TrialRecord>& records, const ChartOptions& options,
                         std::ostream& log) {
  if (options.gnuplot.empty()) return false;
  const auto data_file = dir / "success_rates.dat";
  const auto script_file = dir / "success_rates.gp";
  std::ofstream(data_file) << success_chart_data(definition, records);
  std::ofstream(script_file) << success_chart_script(definition, data_file.filename(),
                                                     "success_rates.png", options);
  return run_gnuplot(dir, "success_rates.gp", "success_rates.png", options, log);
}

}  // namespace gv2r::exp
