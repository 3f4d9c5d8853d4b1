#include "fdem/core/child_process.hpp"

#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>

#include "fdem/core/interrupt.hpp"

namespace fdem {

std::string crash_in_child(FunctionRef<void()> work) {
  const pid_t parent = ::getpid();
  const pid_t child = ::fork();
  if (child < 0) return "";
  if (child == 0) {
    std::signal(SIGINT, SIG_DFL);  // not fdem's handlers: a Ctrl-C ends the child too
    std::signal(SIGTERM, SIG_DFL);
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) _exit(0);  // fdem died before prctl
    try {
      work();
    } catch (...) {
    }
    _exit(0);
  }
  // Wait without reaping (WNOWAIT), so that the child's id stays its own
  // while an interrupt may still kill it; then reap.
  set_interrupt_child(child);
  siginfo_t info = {};
  int waited;
  while ((waited = ::waitid(P_PID, id_t(child), &info, WEXITED | WNOWAIT)) < 0 && errno == EINTR) {
  }
  set_interrupt_child(0);
  int status = 0;
  while (::waitpid(child, &status, 0) < 0 && errno == EINTR) {
  }
  if (waited < 0 || (WIFEXITED(status) && WEXITSTATUS(status) == 0)) return "";
  return WIFSIGNALED(status) ? std::string(strsignal(WTERMSIG(status)))
                             : "exit status " + std::to_string(WEXITSTATUS(status));
}

}  // namespace fdem
