// The regression gate of CI: experiments/ci_smoke.yaml against its committed reference
// (experiments/reference/ci_smoke.json). The shipped code agrees with it; a gate whose
// validity rules are loosened on purpose changes outcomes and statistics, and the run exits 3
// naming the trials and the statistics that moved.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "tests/fixtures/cli.hpp"

namespace {

namespace fs = std::filesystem;

using gv2r::fixtures::CliResult;

CliResult run_gate(const std::string& name, const std::string& extra = "") {
  const fs::path out = fs::path(GV2R_TEST_OUTPUT_DIR) / name;
  fs::remove_all(out);
  const fs::path source(GV2R_SOURCE_DIR);
  return gv2r::fixtures::run_cli(
      "experiment " + (source / "experiments" / "ci_smoke.yaml").string() + " --out " +
      out.string() + " -j 2 -q --reference " +
      (source / "experiments" / "reference" / "ci_smoke.json").string() + extra);
}

TEST(RegressionGate, TheShippedCodeAgreesWithTheReference) {
  const CliResult r = run_gate("regression_gate");
  EXPECT_EQ(r.exit_code, 0) << r.output();
  EXPECT_NE(r.output().find("12 trials agree with the reference"), std::string::npos) << r.output();
}

TEST(RegressionGate, ALoosenedGateFailsNamingTheTrialsAndStatisticsThatMoved) {
  // Accept candidates with almost no valid frames and any run of invalid ones.
  const CliResult r = run_gate("regression_gate_loosened",
                               " --set verify.eta_valid=0.1 --set verify.max_invalid_run=60");
  EXPECT_EQ(r.exit_code, 3) << r.output();
  EXPECT_NE(r.err.find("regression: genvid2robot/delivery/fixed/0 (seed 21000): outcome"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("regression: genvid2robot translation_error_mm: mean"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("--update-reference"), std::string::npos) << r.err;
}

}  // namespace
