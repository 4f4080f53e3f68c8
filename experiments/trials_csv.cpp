#include "experiments/trials_csv.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "core/common/error.hpp"
#include "core/io/text_file.hpp"

namespace gv2r::exp {
namespace {

std::string format_number(double value) {
  if (std::isnan(value)) return "";
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, result.ptr);
}

std::string format_optional_bool(const std::optional<bool>& value) {
  return value ? (*value ? "true" : "false") : "";
}

std::string quote_if_needed(const std::string& text) {
  if (text.find_first_of(",\"") == std::string::npos) return text;
  std::string quoted = "\"";
  for (const char c : text) {
    if (c == '"') quoted += '"';
    quoted += c;
  }
  return quoted + "\"";
}

// A message must stay on one line of the file.
std::string one_line(std::string text) {
  for (char& c : text)
    if (c == '\n' || c == '\r') c = ' ';
  return text;
}

std::vector<std::string> all_fields(const TrialRecord& r) {
  return {r.variant,
          r.method,
          r.task,
          r.perturb,
          std::to_string(r.trial_index),
          std::to_string(r.seed),
          r.success ? "true" : "false",
          std::string(to_string(r.failure)),
          std::to_string(r.candidates_drawn),
          std::to_string(r.candidates_accepted),
          format_number(r.reprojection_error_px),
          format_number(r.anchor_survival),
          format_number(r.valid_pnp_rate),
          format_number(r.rotation_error_deg),
          format_number(r.translation_error_mm),
          format_number(r.depth_error_compensated_mm),
          format_number(r.depth_error_uncompensated_mm),
          format_number(r.times.video_s),
          format_number(r.times.anchors_s),
          format_number(r.times.tracking_s),
          format_number(r.times.pnp_s),
          format_number(r.times.grasp_s),
          format_number(r.times.ik_s),
          format_number(r.times.execution_s),
          format_number(r.wall_time_s),
          one_line(r.error),
          r.commit,
          format_number(r.screen_rejected),
          format_number(r.semantically_wrong),
          format_number(r.screen_false_accepts),
          format_number(r.screen_false_rejects),
          format_optional_bool(r.selected_wrong_semantics)};
}

// Columns that differ between two runs of the same trial: its timings and the build that ran it.
bool varies_between_runs(const std::string& name) {
  return name.rfind("time_", 0) == 0 || name == "wall_time_s" || name == "commit";
}

std::vector<std::string> split_csv_line(const std::string& line, const std::string& where) {
  std::vector<std::string> fields;
  std::string field;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        field += c;
      }
    } else if (c == '"' && field.empty()) {
      quoted = true;
    } else if (c == ',') {
      fields.push_back(field);
      field.clear();
    } else {
      field += c;
    }
  }
  core::require_input(!quoted, where + ": unterminated quoted field");
  fields.push_back(field);
  return fields;
}

double parse_double(const std::string& text, const std::string& where) {
  if (text.empty()) return kNotMeasured;
  double value = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  core::require_input(ec == std::errc() && end == text.data() + text.size(),
                      where + ": not a number: '" + text + "'");
  return value;
}

std::optional<bool> parse_optional_bool(const std::string& text, const std::string& where) {
  if (text.empty()) return std::nullopt;
  core::require_input(text == "true" || text == "false", where + ": expected true, false or empty");
  return text == "true";
}

template <typename Int>
Int parse_integer(const std::string& text, const std::string& where) {
  Int value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  core::require_input(!text.empty() && ec == std::errc() && end == text.data() + text.size(),
                      where + ": not a whole number: '" + text + "'");
  return value;
}

TrialRecord parse_row(const std::vector<std::string>& fields, const std::string& where) {
  const auto& columns = trials_csv_columns();
  auto cell = [&](std::size_t i) -> const std::string& { return fields[i]; };
  auto at = [&](std::size_t i) { return where + ": column '" + columns[i] + "'"; };
  TrialRecord r;
  std::size_t i = 0;
  r.variant = cell(i++);
  r.method = cell(i++);
  r.task = cell(i++);
  r.perturb = cell(i++);
  r.trial_index = parse_integer<int>(cell(i), at(i));
  ++i;
  r.seed = parse_integer<std::uint64_t>(cell(i), at(i));
  ++i;
  core::require_input(cell(i) == "true" || cell(i) == "false", at(i) + ": expected true or false");
  r.success = cell(i++) == "true";
  r.failure = core::parse_trial_failure(cell(i), at(i));
  ++i;
  r.candidates_drawn = parse_integer<int>(cell(i), at(i));
  ++i;
  r.candidates_accepted = parse_integer<int>(cell(i), at(i));
  ++i;
  for (double* field :
       {&r.reprojection_error_px, &r.anchor_survival, &r.valid_pnp_rate, &r.rotation_error_deg,
        &r.translation_error_mm, &r.depth_error_compensated_mm, &r.depth_error_uncompensated_mm,
        &r.times.video_s, &r.times.anchors_s, &r.times.tracking_s, &r.times.pnp_s, &r.times.grasp_s,
        &r.times.ik_s, &r.times.execution_s, &r.wall_time_s}) {
    *field = parse_double(cell(i), at(i));
    ++i;
  }
  r.error = cell(i++);
  // Files from before the last columns end here or after the commit.
  if (i < fields.size()) r.commit = cell(i++);
  if (i < fields.size()) {
    for (double* field : {&r.screen_rejected, &r.semantically_wrong, &r.screen_false_accepts,
                          &r.screen_false_rejects}) {
      *field = parse_double(cell(i), at(i));
      ++i;
    }
    r.selected_wrong_semantics = parse_optional_bool(cell(i), at(i));
    ++i;
  }
  core::require_input(r.success == (r.failure == core::TrialFailure::none),
                      where + ": success and failure disagree");
  return r;
}

// The number of columns of a file with this header: today's, or those of a file written before
// the last columns (today's up to "error" or "commit"). Throws core::InputError otherwise.
std::size_t header_columns(const std::string& line, const std::string& where) {
  const auto& columns = trials_csv_columns();
  std::string header;
  for (std::size_t n = 1; n <= columns.size(); ++n) {
    header += (n == 1 ? "" : ",") + columns[n - 1];
    const bool known =
        n == columns.size() || columns[n - 1] == "error" || columns[n - 1] == "commit";
    if (known && line == header) return n;
  }
  throw core::InputError(where + ": not a trials.csv header (expected " + header + ")");
}

void fsync_path(const std::filesystem::path& path) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

const std::vector<std::string>& trials_csv_columns() {
  static const std::vector<std::string> columns = {"variant",
                                                   "method",
                                                   "task",
                                                   "perturb",
                                                   "trial",
                                                   "seed",
                                                   "success",
                                                   "failure",
                                                   "candidates_drawn",
                                                   "candidates_accepted",
                                                   "reprojection_error_px",
                                                   "anchor_survival",
                                                   "valid_pnp_rate",
                                                   "rotation_error_deg",
                                                   "translation_error_mm",
                                                   "depth_error_compensated_mm",
                                                   "depth_error_uncompensated_mm",
                                                   "time_video_s",
                                                   "time_anchors_s",
                                                   "time_tracking_s",
                                                   "time_pnp_s",
                                                   "time_grasp_s",
                                                   "time_ik_s",
                                                   "time_execution_s",
                                                   "wall_time_s",
                                                   "error",
                                                   "commit",
                                                   "screen_rejected",
                                                   "semantically_wrong",
                                                   "screen_false_accepts",
                                                   "screen_false_rejects",
                                                   "selected_wrong_semantics"};
  return columns;
}

std::string trials_csv_header() {
  std::string header;
  for (const auto& column : trials_csv_columns()) header += (header.empty() ? "" : ",") + column;
  return header + "\n";
}

std::string format_trial_row(const TrialRecord& record) {
  std::string line;
  bool first = true;
  for (const auto& field : all_fields(record)) {
    if (!first) line += ',';
    line += quote_if_needed(field);
    first = false;
  }
  return line + "\n";
}

const std::vector<std::string>& deterministic_columns() {
  static const std::vector<std::string> columns = [] {
    std::vector<std::string> result;
    for (const auto& column : trials_csv_columns())
      if (!varies_between_runs(column)) result.push_back(column);
    return result;
  }();
  return columns;
}

std::vector<std::string> deterministic_fields(const TrialRecord& record) {
  const auto fields = all_fields(record);
  const auto& columns = trials_csv_columns();
  std::vector<std::string> result;
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (!varies_between_runs(columns[i])) result.push_back(fields[i]);
  return result;
}

TrialsCsv read_trials_csv(const std::filesystem::path& path) {
  TrialsCsv csv;
  const std::string text = core::read_file_text(path).value_or(std::string());
  if (text.empty()) return csv;  // missing, unreadable or empty: no trials yet
  std::size_t start = 0;
  int line_number = 0;
  std::size_t columns = 0;
  while (start < text.size()) {
    const std::size_t end = text.find('\n', start);
    ++line_number;
    if (end == std::string::npos) {
      // A row without its newline was torn by a crash: it is not a finished trial.
      csv.dropped_partial_line = true;
      break;
    }
    const std::string line = text.substr(start, end - start);
    start = end + 1;
    const std::string where = path.string() + ":" + std::to_string(line_number);
    if (line_number == 1) {
      columns = header_columns(line, where);
      continue;
    }
    if (line.empty()) continue;
    const auto fields = split_csv_line(line, where);
    core::require_input(fields.size() == columns, where + ": expected " + std::to_string(columns) +
                                                      " columns, found " +
                                                      std::to_string(fields.size()));
    csv.records.push_back(parse_row(fields, where));
  }
  return csv;
}

void write_trials_csv(const std::filesystem::path& path, const std::vector<TrialRecord>& records) {
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  const std::filesystem::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << trials_csv_header();
    for (const auto& record : records) out << format_trial_row(record);
    out.flush();
    if (!out.good()) throw std::runtime_error(tmp.string() + ": cannot write");
  }
  fsync_path(tmp);
  std::filesystem::rename(tmp, path);
  fsync_path(path.has_parent_path() ? path.parent_path() : std::filesystem::path("."));
}

TrialsCsvAppender::TrialsCsvAppender(const std::filesystem::path& path) : path_(path) {
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  const bool fresh = !std::filesystem::exists(path) || std::filesystem::file_size(path) == 0;
  if (fresh) {
    write_trials_csv(path, {});
  } else {
    // A file from before the last columns gets today's header (those cells of its rows empty), so
    // that the rows appended now match it. Only the header line is read to tell.
    std::string header;
    std::getline(std::ifstream(path, std::ios::binary), header);
    if (header + "\n" != trials_csv_header()) write_trials_csv(path, read_trials_csv(path).records);
  }
  fd_ = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (fd_ < 0)
    throw std::runtime_error(path.string() +
                             ": cannot open for appending: " + std::strerror(errno));
}

TrialsCsvAppender::~TrialsCsvAppender() {
  if (fd_ >= 0) ::close(fd_);
}

void TrialsCsvAppender::append(const TrialRecord& record) { write_line(format_trial_row(record)); }

void TrialsCsvAppender::write_line(const std::string& line) {
  const std::lock_guard<std::mutex> guard(mutex_);
  std::size_t written = 0;
  while (written < line.size()) {
    const ssize_t n = ::write(fd_, line.data() + written, line.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0)
      throw std::runtime_error(path_.string() + ": cannot append a row: " + std::strerror(errno));
    written += static_cast<std::size_t>(n);
  }
  if (::fsync(fd_) != 0)
    throw std::runtime_error(path_.string() + ": fsync failed: " + std::strerror(errno));
}

}  // namespace gv2r::exp
