#pragma once
/// \file When and how the step's loops run on several threads.
#include <omp.h>

#include "fdem/core/thread_team.hpp"

namespace fdem {

/// Loops shorter than this run on one thread: below it handing the work to
/// the other threads costs more than it saves.
constexpr long kParallelMin = 4096;

/// Whether a loop of n iterations runs on the step team's threads
/// (omp_get_max_threads() of them, the `--threads` option). On one thread
/// the loop simply runs: even an OpenMP region of one thread ends in a
/// barrier whose futex call costs about a microsecond on this project's
/// virtual machines (measured with strace: 3 calls a step).
inline bool run_parallel(long n) { return n >= kParallelMin && omp_get_max_threads() > 1; }

/// body(begin, end) over a split of [0, n) into one contiguous range per
/// thread of the step team when run_parallel(n), else body(0, n). The
/// ranges must touch their own data only.
template <class Body>
inline void parallel_ranges(long n, const Body& body) {
  if (run_parallel(n)) {
    step_team().run([&](long me, long threads) { body(me * n / threads, (me + 1) * n / threads); });
  } else {
    body(0, n);
  }
}

}  // namespace fdem
