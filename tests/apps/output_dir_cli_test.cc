// Every command that writes an output folder refuses an --out that names an existing file
// (exit 2, one line naming --out and the path) before doing any work; a symbolic link loop
// among the candidates is bad input too, not an internal error.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "tests/fixtures/cli.hpp"

namespace {
namespace fs = std::filesystem;

using gv2r::fixtures::CliResult;
using gv2r::fixtures::run_cli;

fs::path fresh_root(const std::string& name) {
  const fs::path root = fs::path(GV2R_TEST_OUTPUT_DIR) / (name + std::to_string(getpid()));
  fs::remove_all(root);
  fs::create_directories(root);
  return root;
}

void expect_one_line_error(const CliResult& r, const std::string& what) {
  EXPECT_EQ(r.exit_code, 2) << r.output();
  EXPECT_NE(r.err.find(what), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

TEST(OutputDirCli, AnOutThatIsAFileIsExitTwoForEveryCommand) {
  const fs::path root = fresh_root("output_dir_cli");
  const fs::path file = root / "result.txt";
  std::ofstream(file) << "not a folder";
  const std::string out = " --out " + file.string();
  const std::string missing = (root / "missing").string();
  const std::string commands[] = {
      "verify --scene " + missing + " --candidates " + missing + out,
      "plan --scene " + missing + " --verification " + missing + out,
      "run --task lifting --backend sim" + out,
      "experiment " + missing + out,
      "synth --frames 2" + out,
      "sim snapshot --task lifting --seed 0" + out,
      "sim videogen --task lifting --count 1" + out,
      "merge " + missing + out,
  };
  for (const std::string& command : commands) {
    SCOPED_TRACE(command);
    expect_one_line_error(run_cli(command),
                          "--out '" + file.string() + "': exists and is not a directory");
  }
  EXPECT_EQ(gv2r::fixtures::read_whole_file(file), "not a folder");
  // A symbolic link loop as --out is named too.
  fs::create_symlink("loop", root / "loop");
  expect_one_line_error(run_cli("synth --frames 2 --out " + (root / "loop").string()),
                        "--out '" + (root / "loop").string() + "': ");
  fs::remove_all(root);
}

TEST(OutputDirCli, ASymbolicLinkLoopAmongTheCandidatesIsExitTwo) {
  const fs::path root = fresh_root("candidate_loop_cli");
  ASSERT_EQ(run_cli("synth --width 160 --height 120 --frames 2 --candidates rigid --out " +
                    (root / "case").string())
                .exit_code,
            0);
  const fs::path candidates = root / "case" / "candidates";
  fs::create_symlink("b.mp4", candidates / "a.mp4");
  fs::create_symlink("a.mp4", candidates / "b.mp4");
  expect_one_line_error(
      run_cli("verify --no-overlays --scene " + (root / "case" / "scene").string() +
              " --candidates " + candidates.string() + " --out " + (root / "out").string()),
      "symbolic link cannot be followed");
  fs::remove_all(root);
}

}  // namespace
