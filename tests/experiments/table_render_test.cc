#include "experiments/table_render.hpp"

#include <gtest/gtest.h>

#include "test_support.hpp"

namespace gv2r::exp {
namespace {

TableCell success_cell(int successes, int trials, bool bold = false) {
  std::vector<TrialRecord> records(trials);
  for (int i = 0; i < successes; ++i) records[i].success = true;
  std::vector<const TrialRecord*> pointers;
  for (const auto& r : records) pointers.push_back(&r);
  TableCell cell;
  cell.metric = find_metric("success");
  cell.value = aggregate_metric(*cell.metric, pointers);
  cell.bold = bold;
  return cell;
}

TableCell mean_cell(const std::string& metric, double value) {
  TableCell cell;
  cell.metric = find_metric(metric);
  cell.value.has_value = true;
  cell.value.value = value;
  cell.value.n = 1;
  return cell;
}

TEST(TableRender, CellText) {
  EXPECT_EQ(format_cell_markdown(success_cell(18, 20)), "90% (18/20) [70, 97]");
  EXPECT_EQ(format_cell_markdown(success_cell(1, 2, true)), "**50% (1/2) [9, 91]**");
  EXPECT_EQ(format_cell_latex(success_cell(18, 20, true)),
            "\\textbf{90\\%} {\\scriptsize(18/20; 70--97)}");
  EXPECT_EQ(format_cell_markdown(mean_cell("anchor_survival", 0.9182)), "91.8%");
  EXPECT_EQ(format_cell_markdown(mean_cell("reprojection_error_px", 3.6)), "3.6 px");
  EXPECT_EQ(format_cell_markdown(mean_cell("time_pnp_s", 0.2043)), "0.2043 s");
  EXPECT_EQ(format_cell_markdown(mean_cell("time_video_s", 185.54)), "185.5 s");
  EXPECT_EQ(format_cell_markdown(mean_cell("candidates_drawn", 2.125)), "2.1");
  EXPECT_EQ(format_cell_latex(mean_cell("pass_rate", 0.61)), "61\\%");
  TableCell count;
  count.value.has_value = true;
  count.value.count = 8;
  count.value.n = 80;
  EXPECT_EQ(format_cell_markdown(count), "8");
  EXPECT_EQ(format_cell_markdown(TableCell{}), "–");
  EXPECT_EQ(format_cell_latex(TableCell{}), "--");
}

TEST(TableRender, LatexEscapes) {
  EXPECT_EQ(latex_escape("w/o filter & 50% #1_a {b} ~^\\"),
            "w/o filter \\& 50\\% \\#1\\_a \\{b\\} \\textasciitilde{}\\textasciicircum{}"
            "\\textbackslash{}");
}

class RenderedTable : public ::testing::Test {
 protected:
  MethodRegistry registry = testing::fake_registry();
  ExperimentDefinition definition = testing::small_definition(registry);
  BuiltTable table;
  void SetUp() override {
    definition.tables[0].paper_values["good"]["pouring"] = "90%";
    std::vector<TrialRecord> records;
    for (const char* variant : {"good", "bad"})
      for (const char* task : {"pouring", "lifting"})
        for (int i = 0; i < 2; ++i) {
          TrialRecord r;
          r.variant = variant;
          r.task = task;
          r.perturb = "fixed";
          r.trial_index = i;
          r.success = std::string(variant) == "good";
          r.failure = r.success ? core::TrialFailure::none : core::TrialFailure::grasp_failure;
          records.push_back(r);
        }
    table = build_table(definition, definition.tables[0], records);
  }
};

TEST_F(RenderedTable, Markdown) {
  const std::string md = render_markdown(definition, table);
  EXPECT_NE(md.find("| Method | Pouring | Lifting | All |\n|---|:-:|:-:|:-:|\n"), std::string::npos)
      << md;
  EXPECT_NE(md.find("| Good | **100% (2/2) [34, 100]** | **100% (2/2) [34, 100]** | **100% (4/4) "
                    "[51, 100]** |\n"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| bad | 0% (0/2) [0, 66] | 0% (0/2) [0, 66] | 0% (0/4) [0, 49] |\n"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("8 of 8 planned trials"), std::string::npos);
  EXPECT_NE(md.find("The paper (real robot):"), std::string::npos);
  EXPECT_NE(md.find("| Good | 90% |  |  |\n"), std::string::npos) << md;
}

TEST_F(RenderedTable, LatexIsBooktabs) {
  const std::string tex = render_latex(definition, table);
  EXPECT_NE(tex.find("\\begin{tabular}{lccc}"), std::string::npos) << tex;
  EXPECT_NE(tex.find("\\toprule\n    \\textbf{Method} & \\textbf{Pouring} & \\textbf{Lifting} & "
                     "\\textbf{All} \\\\\n    \\midrule\n"),
            std::string::npos)
      << tex;
  EXPECT_NE(tex.find("\\bottomrule"), std::string::npos);
  EXPECT_NE(tex.find("\\label{tab:small_success}"), std::string::npos);
}

TEST_F(RenderedTable, CsvHasOneLinePerCell) {
  const std::string csv = render_csv(table);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 2 * 3);
  EXPECT_NE(csv.find("success,bad,all,success,4,0,0,0,0.48989"), std::string::npos) << csv;
  EXPECT_NE(csv.find("success,good,pouring,success,2,2,1,0.34238"), std::string::npos) << csv;
}

}  // namespace
}  // namespace gv2r::exp
