#include "experiments/trials_csv.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <thread>

#include "core/common/error.hpp"
#include "test_support.hpp"

namespace gv2r::exp {
namespace {

using testing::fresh_dir;
using testing::read_text;
using testing::write_text;

TrialRecord sample_record(int index) {
  TrialRecord r;
  r.variant = "genvid2robot";
  r.method = "genvid2robot";
  r.task = "pouring";
  r.perturb = "fixed";
  r.trial_index = index;
  r.seed = 1000 + static_cast<std::uint64_t>(index);
  r.success = index % 2 == 0;
  r.failure = r.success ? core::TrialFailure::none : core::TrialFailure::keypoint_loss;
  r.candidates_drawn = 3;
  r.candidates_accepted = 1;
  r.reprojection_error_px = 0.1 + index;  // not exactly representable: shortest round trip
  r.anchor_survival = 0.95;
  r.times.pnp_s = 1.0 / 3.0;
  r.wall_time_s = 12.5;
  r.commit = "0123456789ab";
  r.screen_rejected = 1;
  r.semantically_wrong = 1;
  r.screen_false_accepts = index % 2;
  r.screen_false_rejects = 1 - index % 2;
  if (r.success) r.selected_wrong_semantics = index % 4 == 2;
  return r;
}

// The record as a file from before the screen columns gives it back: those cells empty.
TrialRecord without_screen_columns(TrialRecord r) {
  r.screen_rejected = r.semantically_wrong = kNotMeasured;
  r.screen_false_accepts = r.screen_false_rejects = kNotMeasured;
  r.selected_wrong_semantics.reset();
  return r;
}

void expect_same(const TrialRecord& a, const TrialRecord& b) {
  EXPECT_EQ(format_trial_row(a), format_trial_row(b));
  EXPECT_EQ(a.id(), b.id());
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.success, b.success);
  EXPECT_EQ(a.failure, b.failure);
  EXPECT_EQ(a.reprojection_error_px, b.reprojection_error_px);  // exact
  EXPECT_EQ(a.times.pnp_s, b.times.pnp_s);
  EXPECT_EQ(a.error, b.error);
  EXPECT_EQ(a.commit, b.commit);
  EXPECT_EQ(a.screen_false_accepts, b.screen_false_accepts);
  EXPECT_EQ(a.screen_false_rejects, b.screen_false_rejects);
  EXPECT_EQ(a.selected_wrong_semantics, b.selected_wrong_semantics);
}

TEST(TrialsCsv, RecordsRoundTripExactly) {
  const auto dir = fresh_dir("trials_csv_round_trip");
  std::vector<TrialRecord> records = {sample_record(0), sample_record(1), sample_record(2)};
  records[1].error = "tracker said \"no\", then\nfailed";
  records[1].failure = core::TrialFailure::error;
  write_trials_csv(dir / "trials.csv", records);
  const TrialsCsv csv = read_trials_csv(dir / "trials.csv");
  EXPECT_FALSE(csv.dropped_partial_line);
  ASSERT_EQ(csv.records.size(), 3u);
  expect_same(csv.records[0], records[0]);
  expect_same(csv.records[2], records[2]);
  EXPECT_TRUE(std::isnan(csv.records[0].rotation_error_deg));
  // The screen's columns: counts, and the selection's truth (empty when nothing was selected).
  EXPECT_EQ(csv.records[0].selected_wrong_semantics, std::optional<bool>(false));
  EXPECT_EQ(csv.records[1].selected_wrong_semantics, std::nullopt);
  EXPECT_EQ(csv.records[2].selected_wrong_semantics, std::optional<bool>(true));
  EXPECT_EQ(csv.records[1].screen_false_accepts, 1.0);
  // Line breaks in messages become spaces, so a row stays one line.
  EXPECT_EQ(csv.records[1].error, "tracker said \"no\", then failed");
  EXPECT_EQ(read_text(dir / "trials.csv").substr(0, trials_csv_header().size()),
            trials_csv_header());
}

TEST(TrialsCsv, MissingOrEmptyFileHasNoRecords) {
  const auto dir = fresh_dir("trials_csv_empty");
  EXPECT_TRUE(read_trials_csv(dir / "none.csv").records.empty());
  write_text(dir / "empty.csv", "");
  EXPECT_TRUE(read_trials_csv(dir / "empty.csv").records.empty());
}

TEST(TrialsCsv, TornLastRowIsDropped) {
  const auto dir = fresh_dir("trials_csv_torn");
  const std::string full =
      trials_csv_header() + format_trial_row(sample_record(0)) + format_trial_row(sample_record(1));
  write_text(dir / "trials.csv", full.substr(0, full.size() - 7));
  const TrialsCsv csv = read_trials_csv(dir / "trials.csv");
  EXPECT_TRUE(csv.dropped_partial_line);
  ASSERT_EQ(csv.records.size(), 1u);
  EXPECT_EQ(csv.records[0].trial_index, 0);
}

TEST(TrialsCsv, MalformedFilesAreInputErrorsNamingTheLine) {
  const auto dir = fresh_dir("trials_csv_bad");
  write_text(dir / "header.csv", "variant,task\n");
  EXPECT_THROW(read_trials_csv(dir / "header.csv"), core::InputError);
  std::string row = format_trial_row(sample_record(0));
  row.replace(row.find(",true,"), 6, ",yes,");
  write_text(dir / "value.csv", trials_csv_header() + row);
  try {
    read_trials_csv(dir / "value.csv");
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("value.csv:2: column 'success'"), std::string::npos)
        << e.what();
  }
  write_text(dir / "short.csv", trials_csv_header() + "a,b,c\n");
  EXPECT_THROW(read_trials_csv(dir / "short.csv"), core::InputError);
}

TEST(TrialsCsv, DeterministicFieldsLeaveOutTimings) {
  TrialRecord a = sample_record(0);
  TrialRecord b = a;
  b.wall_time_s = 99.0;
  b.times.video_s = 3.0;
  b.commit = "fedcba987654-dirty";
  EXPECT_EQ(deterministic_fields(a), deterministic_fields(b));
  b.candidates_drawn = 4;
  EXPECT_NE(deterministic_fields(a), deterministic_fields(b));
  EXPECT_EQ(deterministic_fields(a).size(), deterministic_columns().size());
  for (const auto& column : deterministic_columns())
    EXPECT_EQ(column.find("time"), std::string::npos);
}

// A trials.csv written before the columns after `last`: its header and rows end at `last`.
std::string up_to_column(const std::vector<TrialRecord>& records, const std::string& last) {
  const auto& columns = trials_csv_columns();
  const auto kept = static_cast<std::size_t>(std::find(columns.begin(), columns.end(), last) -
                                             columns.begin() + 1);
  auto first_cells = [kept](const std::string& line) {
    std::size_t end = 0;
    for (std::size_t n = 0; n < kept; ++n) end = line.find_first_of(",\n", end + (n > 0));
    return line.substr(0, end) + "\n";
  };
  std::string text = first_cells(trials_csv_header());
  for (const TrialRecord& r : records) text += first_cells(format_trial_row(r));
  return text;
}

TEST(TrialsCsv, AFileFromBeforeTheCommitColumnIsReadAndAppendedTo) {
  const auto dir = fresh_dir("trials_csv_before_commit");
  write_text(dir / "trials.csv", up_to_column({sample_record(0), sample_record(1)}, "error"));
  TrialsCsv csv = read_trials_csv(dir / "trials.csv");
  ASSERT_EQ(csv.records.size(), 2u);
  EXPECT_EQ(csv.records[1].commit, "");
  EXPECT_EQ(deterministic_fields(csv.records[1]),
            deterministic_fields(without_screen_columns(sample_record(1))));
  {
    TrialsCsvAppender appender(dir / "trials.csv");
    appender.append(sample_record(2));
  }
  EXPECT_EQ(read_text(dir / "trials.csv").substr(0, trials_csv_header().size()),
            trials_csv_header());
  csv = read_trials_csv(dir / "trials.csv");
  ASSERT_EQ(csv.records.size(), 3u);
  EXPECT_EQ(csv.records[0].commit, "");
  EXPECT_EQ(csv.records[2].commit, "0123456789ab");
}

TEST(TrialsCsv, AFileFromBeforeTheScreenColumnsIsReadAndAppendedTo) {
  const auto dir = fresh_dir("trials_csv_before_screen");
  write_text(dir / "trials.csv", up_to_column({sample_record(0), sample_record(1)}, "commit"));
  TrialsCsv csv = read_trials_csv(dir / "trials.csv");
  ASSERT_EQ(csv.records.size(), 2u);
  EXPECT_EQ(csv.records[1].commit, "0123456789ab");
  EXPECT_TRUE(std::isnan(csv.records[1].screen_false_accepts));
  EXPECT_EQ(csv.records[0].selected_wrong_semantics, std::nullopt);
  EXPECT_EQ(format_trial_row(csv.records[1]),
            format_trial_row(without_screen_columns(sample_record(1))));
  TrialsCsvAppender(dir / "trials.csv").append(sample_record(2));
  csv = read_trials_csv(dir / "trials.csv");
  ASSERT_EQ(csv.records.size(), 3u);
  expect_same(csv.records[2], sample_record(2));
  // A header cut anywhere else is not a trials.csv.
  write_text(dir / "cut.csv", up_to_column({sample_record(0)}, "screen_rejected"));
  EXPECT_THROW(read_trials_csv(dir / "cut.csv"), core::InputError);
}

TEST(TrialsCsv, ConcurrentAppendsKeepEveryRowWhole) {
  const auto dir = fresh_dir("trials_csv_append");
  {
    TrialsCsvAppender appender(dir / "trials.csv");
    std::vector<std::thread> threads;
    for (int t = 0; t < 4; ++t)
      threads.emplace_back([&appender, t] {
        for (int i = 0; i < 10; ++i) {
          TrialRecord record = sample_record(t * 10 + i);
          record.error = std::string(200, 'x');  // long rows
          appender.append(record);
        }
      });
    for (auto& thread : threads) thread.join();
  }
  // Reopening appends after the existing rows (no second header).
  TrialsCsvAppender(dir / "trials.csv").append(sample_record(40));
  const TrialsCsv csv = read_trials_csv(dir / "trials.csv");
  ASSERT_EQ(csv.records.size(), 41u);
  std::vector<bool> seen(41, false);
  for (const auto& record : csv.records) seen.at(record.trial_index) = true;
  EXPECT_EQ(std::count(seen.begin(), seen.end(), true), 41);
}

}  // namespace
}  // namespace gv2r::exp
