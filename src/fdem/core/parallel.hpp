#pragma once
/// \file When the step's loops run on the OpenMP threads.
#include <omp.h>

namespace fdem {

/// Loops shorter than this run on one thread: below it the parallel
/// region's start-up costs more than the work.
constexpr long kParallelMin = 4096;

/// Whether a loop of n iterations runs on the OpenMP threads. On one
/// thread no OpenMP region is entered at all: even a region of one thread
/// ends in a barrier whose futex call costs about a microsecond on this
/// project's virtual machines (measured with strace: 3 calls a step).
inline bool run_parallel(long n) { return n >= kParallelMin && omp_get_max_threads() > 1; }

/// body(begin, end) over a split of [0, n) into one contiguous range per
/// thread when run_parallel(n), else body(0, n). The ranges must touch
/// their own data only.
template <class Body>
inline void parallel_ranges(long n, Body body) {
  if (run_parallel(n)) {
#pragma omp parallel
    {
      const long threads = omp_get_num_threads(), me = omp_get_thread_num();
      body(me * n / threads, (me + 1) * n / threads);
    }
  } else {
    body(0, n);
  }
}

}  // namespace fdem
