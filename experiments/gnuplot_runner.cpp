#include "experiments/gnuplot_runner.hpp"

#include <sys/wait.h>

#include <cstdlib>

namespace gv2r::exp {
namespace {

std::string shell_quote(const std::string& text) {
  std::string quoted = "'";
  for (const char c : text) {
    if (c == '\'')
      quoted += "'\\''";
    else
      quoted += c;
  }
  return quoted + "'";
}

int exit_status(int system_result) {
  if (system_result == -1) return -1;
  return WIFEXITED(system_result) ? WEXITSTATUS(system_result) : -1;
}

}  // namespace

std::string gnuplot_quote(const std::string& text) {
  std::string quoted = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') quoted += '\\';
    quoted += c;
  }
  return quoted + "\"";
}

bool run_gnuplot(const std::filesystem::path& dir, const std::string& script,
                 const std::string& png, const ChartOptions& options, std::ostream& log) {
  const auto png_file = dir / png;
  const std::string probe = "command -v " + shell_quote(options.gnuplot) + " >/dev/null 2>&1";
  if (exit_status(std::system(probe.c_str())) != 0) {
    log << "warning: " << options.gnuplot << " not found; skipping " << png_file.string()
        << " (install gnuplot-nox, or draw it later with: cd " << dir.string() << " && gnuplot "
        << script << ")\n";
    return false;
  }
  std::filesystem::remove(png_file);
  const std::string command = "cd " + shell_quote(dir.string()) + " && " +
                              shell_quote(options.gnuplot) + " " + shell_quote(script) +
                              " >gnuplot.log 2>&1";
  const int status = exit_status(std::system(command.c_str()));
  if (status != 0 || !std::filesystem::exists(png_file)) {
    log << "warning: gnuplot failed (exit " << status << ", see " << (dir / "gnuplot.log").string()
        << "); skipping " << png_file.string() << "\n";
    return false;
  }
  std::filesystem::remove(dir / "gnuplot.log");
  return true;
}

}  // namespace gv2r::exp
