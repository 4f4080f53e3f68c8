#pragma once
// Runs one fuzz case in a forked child, as the command-line tool would run it, and classifies
// what happened: the child's exit code (0 correct, 2 bad input, 3 not achieved, 4 hardware
// fault, 6 a wrong result, 1 an internal error), a signal (crash), the time limit (hang), or an
// address-space cap (an allocation far beyond what the input holds fails and shows as an
// internal error). The child's one-line message comes back through a pipe. Header-only.

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <functional>
#include <string>
#include <thread>

#include "core/common/error.hpp"

namespace gv2r::fuzz {

enum class Outcome { correct, bad_input, not_achieved, hardware_fault, wrong, crash, hang };

struct CaseResult {
  Outcome outcome = Outcome::crash;
  int exit_code = -1;
  std::string message;
};

/// The body returns 0 (correct), 3 (not achieved) or 6 (wrong) and may set `message`; it
/// throws as the commands do.
using CaseBody = std::function<int(std::string& message)>;

inline long virtual_memory_bytes() {
  std::ifstream statm("/proc/self/statm");
  long pages = 0;
  statm >> pages;
  return pages * sysconf(_SC_PAGESIZE);
}

[[noreturn]] inline void finish_child(int pipe_fd, int code, const std::string& message) {
  const std::string text = message.substr(0, 4000);
  if (!text.empty() && write(pipe_fd, text.data(), text.size()) < 0) code = 1;
  _exit(code);
}

[[noreturn]] inline void run_child(const CaseBody& body, int pipe_fd, long extra_memory_bytes,
                                   int timeout_s) {
  const rlim_t cap = static_cast<rlim_t>(virtual_memory_bytes() + extra_memory_bytes);
  const rlimit limit{cap, cap};
  setrlimit(RLIMIT_AS, &limit);
  alarm(static_cast<unsigned>(timeout_s + 5));  // the parent kills first; a last resort
  std::string message;
  try {
    const int code = body(message);
    finish_child(pipe_fd, code, message);
  } catch (const core::InputError& e) {
    finish_child(pipe_fd, 2, e.what());
  } catch (const core::HardwareFault& e) {
    finish_child(pipe_fd, 4, e.what());
  } catch (const std::exception& e) {
    finish_child(pipe_fd, 1, std::string("internal error: ") + e.what());
  } catch (...) {
    finish_child(pipe_fd, 1, "internal error: unknown exception");
  }
}

inline Outcome outcome_of_exit(int code) {
  switch (code) {
    case 0:
      return Outcome::correct;
    case 2:
      return Outcome::bad_input;
    case 3:
      return Outcome::not_achieved;
    case 4:
      return Outcome::hardware_fault;
    case 6:
      return Outcome::wrong;
    default:
      return Outcome::crash;
  }
}

inline CaseResult run_sandboxed(const CaseBody& body, int timeout_s, long extra_memory_bytes) {
  int fds[2];
  if (pipe(fds) != 0) return {Outcome::crash, -1, "pipe failed"};
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    close(fds[0]);
    run_child(body, fds[1], extra_memory_bytes, timeout_s);
  }
  close(fds[1]);
  CaseResult result;
  int status = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(timeout_s);
  while (waitpid(pid, &status, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() > deadline) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      close(fds[0]);
      return {Outcome::hang, -1, "no answer within " + std::to_string(timeout_s) + " s"};
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  char buffer[4096];
  for (ssize_t got; (got = read(fds[0], buffer, sizeof buffer)) > 0;)
    result.message.append(buffer, static_cast<size_t>(got));
  close(fds[0]);
  if (WIFSIGNALED(status)) {
    result.outcome = Outcome::crash;
    result.message = "signal " + std::to_string(WTERMSIG(status)) + " " + result.message;
    return result;
  }
  result.exit_code = WEXITSTATUS(status);
  result.outcome = outcome_of_exit(result.exit_code);
  return result;
}

}  // namespace gv2r::fuzz
