// The `verify` command through the real binary: exit codes and one-line messages.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "core/io/npy.hpp"
#include "core/synthetic/synthetic_candidates.hpp"
#include "tests/fixtures/cli.hpp"

namespace {
namespace fs = std::filesystem;

using gv2r::fixtures::CliResult;
using gv2r::fixtures::run_cli;

std::string last_line(const std::string& text) {
  const std::string trimmed =
      text.empty() || text.back() != '\n' ? text : text.substr(0, text.size() - 1);
  const std::size_t start = trimmed.rfind('\n');
  return start == std::string::npos ? trimmed : trimmed.substr(start + 1);
}

int count_lines_with(const std::string& text, const std::string& needle) {
  int count = 0;
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    if (text.substr(start, end - start).find(needle) != std::string::npos) ++count;
    start = end + 1;
  }
  return count;
}

class VerifyCli : public ::testing::Test {
 protected:
  static void TearDownTestSuite() { fs::remove_all(root_); }
  static void SetUpTestSuite() {
    root_ = fs::path(GV2R_TEST_OUTPUT_DIR) /
            ("verify_cli" + std::to_string(getpid()));  // ctest runs tests as parallel processes
    fs::remove_all(root_);
    gv2r::core::SyntheticCaseOptions options;
    options.width = 320;
    options.height = 240;
    options.frames = 48;
    options.candidates = {"rigid", "nonrigid"};
    gv2r::core::write_synthetic_case(root_ / "case", options);
  }
  static fs::path scene() { return root_ / "case" / "scene"; }
  static fs::path candidates_with(const std::string& name) {
    const fs::path dir = root_ / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
  }
  static std::string verify(const fs::path& scene_dir, const fs::path& candidates,
                            const std::string& extra = "") {
    return "verify --scene " + scene_dir.string() + " --candidates " + candidates.string() +
           " --out " + (root_ / "out").string() + " --no-overlays " + extra;
  }
  static fs::path root_;
};
fs::path VerifyCli::root_;

TEST_F(VerifyCli, AcceptsTheRigidCandidateAndExitsZero) {
  const auto r = run_cli(verify(scene(), root_ / "case" / "candidates"));
  EXPECT_EQ(r.exit_code, 0) << r.output();
  EXPECT_NE(r.output().find("selected: rigid"), std::string::npos) << r.output();
  EXPECT_TRUE(fs::exists(root_ / "out" / "result.json"));
  EXPECT_TRUE(fs::exists(root_ / "out" / "config.yaml"));
}

TEST_F(VerifyCli, PrintsEachStageAsItStartsAndEndsAndWhyTheSelectedOneWon) {
  const auto r = run_cli(verify(scene(), root_ / "case" / "candidates"));
  ASSERT_EQ(r.exit_code, 0) << r.output();
  // Stage lines on stderr, stamped, plain (not a terminal: no bar), in order.
  std::size_t at = 0;
  for (const std::string line :
       {"] anchors ...\n", "] anchors: ", "] tracking nonrigid (1/2) ...\n",
        "] tracking nonrigid (1/2): 48 frames, ", "] verification nonrigid (1/2): rejected: ",
        "] tracking rigid (2/2) ...\n", "] verification rigid (2/2): accepted, e_mean ",
        "] selection: selected rigid: the only accepted candidate, C "}) {
    const std::size_t found = r.err.find(line, at);
    EXPECT_NE(found, std::string::npos) << line << " after " << at << " in\n" << r.err;
    if (found != std::string::npos) at = found;
  }
  EXPECT_EQ(r.err.find('\r'), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("rigid t=1 "), std::string::npos) << r.err;  // no detail without -v
  // The summary on stdout says why too.
  EXPECT_NE(r.out.find("selected rigid: the only accepted candidate, C "), std::string::npos)
      << r.out;
}

TEST_F(VerifyCli, QuietPrintsOnlyTheFinalLineAndLogTxtKeepsTheVerboseLog) {
  const auto r = run_cli(verify(scene(), root_ / "case" / "candidates", "-q"));
  ASSERT_EQ(r.exit_code, 0) << r.output();
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(std::ranges::count(r.out, '\n'), 1) << r.out;
  EXPECT_EQ(r.out.rfind("selected: rigid;", 0), 0u) << r.out;
  const std::string log = gv2r::fixtures::read_whole_file(root_ / "out" / "log.txt");
  for (const char* line : {"] anchors ...", "] verification rigid (2/2): accepted", "] rigid t=1 ",
                           "] selected: rigid;"})
    EXPECT_NE(log.find(line), std::string::npos) << line << " in\n" << log;
  // -v prints the per-frame detail; -q and -v exclude each other.
  const auto verbose = run_cli(verify(scene(), root_ / "case" / "candidates", "-v"));
  EXPECT_NE(verbose.err.find("] rigid t=1 "), std::string::npos) << verbose.err;
  EXPECT_EQ(run_cli(verify(scene(), root_ / "case" / "candidates", "-q -v")).exit_code, 2);
}

TEST_F(VerifyCli, BadInputFoundLateIsOneLineWithQuiet) {
  const fs::path garbage = candidates_with("garbage_quiet");
  std::ofstream(garbage / "broken.mp4") << "this is not a video";
  const auto r = run_cli(verify(scene(), garbage, "-q"));
  EXPECT_EQ(r.exit_code, 2) << r.output();
  EXPECT_EQ(std::ranges::count(r.output(), '\n'), 1) << r.output();
  EXPECT_NE(r.err.find("broken.mp4"), std::string::npos) << r.err;
}

TEST_F(VerifyCli, NoAcceptedCandidateExitsThree) {
  const fs::path dir = candidates_with("only_nonrigid");
  fs::copy(root_ / "case" / "candidates" / "nonrigid.mp4", dir / "nonrigid.mp4");
  const auto r = run_cli(verify(scene(), dir));
  EXPECT_EQ(r.exit_code, 3) << r.output();
  EXPECT_NE(r.output().find("selected: none"), std::string::npos) << r.output();
}

TEST_F(VerifyCli, BadInputsExitTwoWithOneLineNamingTheProblem) {
  // The message is one line, the last; stage lines printed before the input was found bad
  // (a video that does not decode is found when it is opened) may precede it on stderr.
  auto expect_error = [](const CliResult& r, const std::string& needle) {
    EXPECT_EQ(r.exit_code, 2) << r.output();
    EXPECT_EQ(r.out, "");
    const std::string last = last_line(r.err);
    EXPECT_EQ(last.rfind("genvid2robot: error: ", 0), 0u) << r.err;
    EXPECT_NE(last.find(needle), std::string::npos) << r.err;
    EXPECT_EQ(count_lines_with(r.err, "error"), 1) << r.err;
  };
  expect_error(run_cli(verify(root_ / "nope", root_ / "case" / "candidates")),
               "scene directory does not exist");
  expect_error(run_cli(verify(scene(), candidates_with("empty"))), "empty");

  const fs::path garbage = candidates_with("garbage");
  std::ofstream(garbage / "broken.mp4") << "this is not a video";
  expect_error(run_cli(verify(scene(), garbage)), "broken.mp4");

  const fs::path single = candidates_with("single");
  {
    cv::VideoWriter w((single / "one.mp4").string(), cv::VideoWriter::fourcc('m', 'p', '4', 'v'),
                      30, cv::Size(320, 240));
    w.write(cv::Mat(240, 320, CV_8UC3, cv::Scalar(10, 200, 30)));
  }
  expect_error(run_cli(verify(scene(), single)), "one.mp4");

  const fs::path wide = candidates_with("wide");
  {
    cv::VideoWriter w((wide / "wide.mp4").string(), cv::VideoWriter::fourcc('m', 'p', '4', 'v'), 30,
                      cv::Size(640, 240));
    for (int i = 0; i < 3; ++i) w.write(cv::Mat(240, 640, CV_8UC3, cv::Scalar(i * 50, 100, 30)));
  }
  expect_error(run_cli(verify(scene(), wide)), "wide.mp4");
  // ... which a fit mode accepts.
  EXPECT_NE(run_cli(verify(scene(), wide, "--set tracking.fit_mode=crop")).exit_code, 2);

  const fs::path tracks = candidates_with("tracks");
  gv2r::core::NpyArray wrong{{48, 3, 2}, std::vector<double>(48 * 3 * 2, 10.0)};
  gv2r::core::write_npy(tracks / "rigid.tracks.npy", wrong);
  gv2r::core::write_npy(tracks / "rigid.visibility.npy",
                        {{48, 3}, std::vector<double>(48 * 3, 1.0)});
  const fs::path one_video = candidates_with("one_video");
  fs::copy(root_ / "case" / "candidates" / "rigid.mp4", one_video / "rigid.mp4");
  expect_error(run_cli(verify(scene(), one_video, "--tracks " + tracks.string())),
               "rigid.tracks.npy");

  expect_error(run_cli(verify(scene(), one_video, "--set verify.no_such_key=1")),
               "unknown key 'verify.no_such_key'");
  const auto missing = run_cli("verify --scene " + scene().string());
  EXPECT_EQ(missing.exit_code, 2) << missing.output();
}

}  // namespace
