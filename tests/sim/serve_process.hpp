#pragma once
// `genvid2robot` as a child process for the tests, with its stdout and stderr on one pipe.

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

namespace gv2r::sim {

class ServeProcess {
 public:
  explicit ServeProcess(const std::vector<std::string>& arguments) {
    int fds[2];
    if (::pipe(fds) != 0) throw std::runtime_error("pipe failed");
    pid_ = ::fork();
    if (pid_ == 0) {
      ::dup2(fds[1], STDOUT_FILENO);
      ::dup2(fds[1], STDERR_FILENO);
      ::close(fds[0]);
      ::close(fds[1]);
      ::unsetenv("DISPLAY");
      std::vector<char*> argv;
      std::vector<std::string> all = {GV2R_CLI_PATH};
      all.insert(all.end(), arguments.begin(), arguments.end());
      for (auto& a : all) argv.push_back(a.data());
      argv.push_back(nullptr);
      ::execv(argv[0], argv.data());
      ::_exit(127);
    }
    ::close(fds[1]);
    out_ = ::fdopen(fds[0], "r");
  }
  ~ServeProcess() {
    if (pid_ > 0 && !waited_) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
    if (out_) ::fclose(out_);
  }
  /// The next output line ("" at end of output).
  std::string line() {
    std::array<char, 1024> buffer{};
    return std::fgets(buffer.data(), buffer.size(), out_) ? std::string(buffer.data()) : "";
  }
  std::string rest() {
    std::string all, next;
    while (!(next = line()).empty()) all += next;
    return all;
  }
  void terminate() { ::kill(pid_, SIGTERM); }
  int wait() {
    int status = 0;
    ::waitpid(pid_, &status, 0);
    waited_ = true;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

 private:
  pid_t pid_ = -1;
  bool waited_ = false;
  FILE* out_ = nullptr;
};

}  // namespace gv2r::sim
