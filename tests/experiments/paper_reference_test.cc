// The definitions' paper references as plain text (experiments/paper_reference.hpp) and the
// Markdown tables that show them: no LaTeX label ("fig:", "\label", "\ref") reaches the text.

#include "experiments/paper_reference.hpp"

#include <gtest/gtest.h>

#include "experiments/table_builder.hpp"
#include "experiments/table_render.hpp"
#include "test_support.hpp"

namespace gv2r::exp {
namespace {

TEST(PaperReference, LabelsBecomeWords) {
  EXPECT_EQ(plain_paper_reference("Fig. fig:success_rate (real-world success rates)"),
            "figure \"success rate\" (real-world success rates)");
  EXPECT_EQ(plain_paper_reference("Sec. sec:failure_analysis (failure analysis)"),
            "section \"failure analysis\" (failure analysis)");
  EXPECT_EQ(plain_paper_reference("Fig. fig:ablation_diagnostics (d)"),
            "figure \"ablation diagnostics\" (d)");
  EXPECT_EQ(plain_paper_reference("Table~\\ref{tab:runtime} and \\label{tab:x}Eq. eq:score"),
            "Table~table \"runtime\" and equation \"score\"");
  EXPECT_EQ(plain_paper_reference("no reference here"), "no reference here");
}

TEST(PaperReference, MarkdownTablesDoNotLeakLatexLabels) {
  const MethodRegistry registry = testing::fake_registry();
  for (const char* paper : {"Fig. fig:success_rate (real-world success rates over 20 trials)",
                            "Sec. sec:failure_analysis (failure analysis)",
                            "Table \\ref{tab:runtime}\\label{tab:runtime_profile}"}) {
    ExperimentDefinition definition = testing::small_definition(registry);
    definition.paper = paper;
    for (const TableSpec& spec : definition.tables) {
      const std::string md = render_markdown(definition, build_table(definition, spec, {}));
      EXPECT_NE(md.find("reproduces the paper's "), std::string::npos) << md;
      for (const char* leak : {"fig:", "sec:", "tab:", "\\label", "\\ref"})
        EXPECT_EQ(md.find(leak), std::string::npos) << leak << " in " << md;
    }
  }
}

}  // namespace
}  // namespace gv2r::exp
