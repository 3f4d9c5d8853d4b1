#pragma once
/// \file The points of a sweep, run side by side: each in a child process
/// of its own (fdem sweep --jobs), so that two runs share no state (Gmsh's,
/// the interrupt flag, the reader child of child_process.hpp) and a point
/// that crashes fails its row alone.
#include <sys/types.h>

#include <cstddef>
#include <vector>

#include "fdem/core/function_ref.hpp"

namespace fdem {

/// The running points' child processes. The sweep that owns it must have
/// started no thread (fork copies the calling thread alone).
class PointProcesses {
 public:
  /// How a point's process ended.
  struct Ended {
    std::size_t index = 0;  ///< the point, as given to start()
    /// Its exit status: work's return value, or 128 + the signal that
    /// ended the process (the shell's convention).
    int status = 0;
    int signal = 0;     ///< the signal that ended the process, 0 when it exited
    double wall_s = 0;  ///< seconds from start() to its end [s]
  };

  PointProcesses() = default;
  PointProcesses(const PointProcesses&) = delete;
  PointProcesses& operator=(const PointProcesses&) = delete;

  /// Forks a child that calls in_child(), then returns work()'s value as its
  /// exit status (1, exit_internal, when work throws). The child is a
  /// process group of its own, so that a terminal's Ctrl-C reaches the
  /// sweep alone, which passes it on once (wait_any): a second copy would
  /// be the child's second signal, which ends it without its checkpoint.
  /// It dies with the sweep (PR_SET_PDEATHSIG, SIGKILL): the sweep's second
  /// signal ends the sweep and its points at once, as it ends a run. Returns
  /// false, starting nothing, when fork fails.
  bool start(std::size_t index, FunctionRef<void()> in_child, FunctionRef<int()> work);

  /// The points running now.
  std::size_t running() const { return children_.size(); }

  /// Waits until one point's process ends (running() > 0) and returns it.
  /// While it waits, a SIGINT or SIGTERM that the sweep received
  /// (interrupt_signal) is passed on to every running point once (stop).
  Ended wait_any();

  /// Sends `signal` to every running point that has not had one from the
  /// sweep yet: each then finishes its step, writes its checkpoint and ends
  /// with 130 (run_case).
  void stop(int signal);

 private:
  struct Child {
    pid_t pid;
    std::size_t index;
    double started;  ///< steady clock [s]
    bool stopped;    ///< the sweep has sent it its signal
  };
  std::vector<Child> children_;
};

}  // namespace fdem
