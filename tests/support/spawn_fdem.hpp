#pragma once
// Running the fdem program in the background, to interrupt it: the kill
// and resume tests (issue 6).
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace fdem::test {

/// A running `fdem <args>` (arguments split at spaces; none may hold one),
/// its stdout and stderr to /dev/null.
class Spawned {
 public:
  explicit Spawned(const std::string& args) {
    std::vector<std::string> words{FDEM_EXE};
    std::istringstream in(args);
    for (std::string w; in >> w;) words.push_back(w);
    std::vector<char*> argv;
    for (auto& w : words) argv.push_back(w.data());
    argv.push_back(nullptr);
    pid_ = fork();
    if (pid_ == 0) {  // only async-signal-safe calls until execv
      const int null = ::open("/dev/null", O_WRONLY);
      dup2(null, 1);
      dup2(null, 2);
      execv(argv[0], argv.data());
      _exit(127);
    }
  }
  ~Spawned() {
    if (pid_ > 0 && !reaped_) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
  }
  Spawned(const Spawned&) = delete;
  Spawned& operator=(const Spawned&) = delete;

  /// The process id.
  pid_t pid() const { return pid_; }

  /// Sends `signal` to the process.
  void signal(int signal) const { kill(pid_, signal); }

  /// Waits for the process; its exit status, or 128 + the signal that
  /// killed it (the shell's convention).
  int wait() {
    if (!reaped_) {
      waitpid(pid_, &status_, 0);
      reaped_ = true;
    }
    const int w = status_;
    return WIFEXITED(w) ? WEXITSTATUS(w) : WIFSIGNALED(w) ? 128 + WTERMSIG(w) : -1;
  }

  /// Whether the process still runs (reaps it when it has ended).
  bool running() {
    if (!reaped_ && waitpid(pid_, &status_, WNOHANG) == pid_) reaped_ = true;
    return !reaped_;
  }

  /// Polls until `path` exists, the process ends or `timeout_s` passes;
  /// returns whether the file appeared while the process still ran.
  bool wait_for_file(const std::filesystem::path& path, double timeout_s = 60) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (std::chrono::steady_clock::now() < end) {
      if (std::filesystem::exists(path)) return running();
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return false;
  }

 private:
  pid_t pid_ = -1;
  bool reaped_ = false;
  int status_ = 0;  ///< waitpid status once reaped
};

}  // namespace fdem::test
