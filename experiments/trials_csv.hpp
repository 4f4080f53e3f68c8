#pragma once
// trials.csv: one row per finished trial, the only input of the tables. Columns (in order):
//   variant, method, task, perturb, trial, seed, success (true/false), failure (TrialFailure),
//   candidates_drawn, candidates_accepted, reprojection_error_px, anchor_survival,
//   valid_pnp_rate, rotation_error_deg, translation_error_mm, depth_error_compensated_mm,
//   depth_error_uncompensated_mm, time_video_s, time_anchors_s, time_tracking_s, time_pnp_s,
//   time_grasp_s, time_ik_s, time_execution_s, wall_time_s, error, commit, screen_rejected,
//   semantically_wrong, screen_false_accepts, screen_false_rejects, selected_wrong_semantics
//   (true/false, empty when nothing was selected)
// Numbers are written in the shortest form that reads back exactly; an empty cell is "not
// measured" (NaN). Text cells are quoted when they hold a comma or a quote; messages never
// hold a line break, so a row is one line.
//
// Appending is crash-safe: each row is one write(2) of a complete line followed by fsync, under
// a lock, so a killed run leaves every finished trial exactly once and at worst (power loss) a
// torn last line without its newline, which the reader drops.

#include <filesystem>
#include <mutex>
#include <string>
#include <vector>

#include "experiments/trial.hpp"

namespace gv2r::exp {

const std::vector<std::string>& trials_csv_columns();
/// The header line, ending in '\n'.
std::string trials_csv_header();
/// One row, ending in '\n'.
std::string format_trial_row(const TrialRecord& record);

/// The columns that a rerun of the same trial reproduces (all but time_*, wall_time_s and
/// commit),
/// as written in the file: two records are "the same trial result" when these are equal.
std::vector<std::string> deterministic_fields(const TrialRecord& record);
/// Names of deterministic_fields(), in the same order.
const std::vector<std::string>& deterministic_columns();

struct TrialsCsv {
  std::vector<TrialRecord> records;   // in file order
  bool dropped_partial_line = false;  // the file ended in a torn row, which was ignored
};

/// Reads a trials.csv. A missing or empty file has no records. A file from before the last
/// columns (its header today's up to `error` or `commit`) is read with those cells empty.
/// Throws core::InputError "<path>:<line>: ..." on a wrong header or a malformed row.
TrialsCsv read_trials_csv(const std::filesystem::path& path);

/// Writes records (header first) atomically: a temporary file, fsync, rename.
void write_trials_csv(const std::filesystem::path& path, const std::vector<TrialRecord>& records);

/// Appends rows to a trials.csv, creating it with its header when missing or empty (a file
/// from before the last columns is rewritten first with today's header, those cells empty).
/// append() is thread-safe. Throws std::runtime_error when the file cannot be written.
class TrialsCsvAppender {
 public:
  explicit TrialsCsvAppender(const std::filesystem::path& path);
  ~TrialsCsvAppender();
  TrialsCsvAppender(const TrialsCsvAppender&) = delete;
  TrialsCsvAppender& operator=(const TrialsCsvAppender&) = delete;

  /// Writes the row with one write(2) and fsyncs before returning.
  void append(const TrialRecord& record);

 private:
  void write_line(const std::string& line);
  std::filesystem::path path_;
  int fd_ = -1;
  std::mutex mutex_;
};

}  // namespace gv2r::exp
