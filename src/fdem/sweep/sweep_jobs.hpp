#pragma once
/// \file How many points of a sweep run side by side, and on how many
/// threads each (fdem sweep --jobs J --threads N).
#include <cstddef>

namespace fdem {

/// J points at once, N threads of the step loop each.
struct SweepJobs {
  int jobs = 1;     ///< J >= 1
  int threads = 1;  ///< N >= 1
};

/// The rule, with T = `budget` (default_thread_count(): OMP_NUM_THREADS
/// when set, else the processors this process may use) and P = `points`,
/// the points left to run; `jobs`, `threads` are the options, 0 when not
/// given:
/// - neither: J = min(T, P), N = T / J (rounded down): the machine filled,
///   J N <= T, points first (a small run scales better over points than
///   over threads: no barrier between them);
/// - only J: N = T / J, at least 1;
/// - only N: J = min(T / N, P), at least 1;
/// - both: as given (run_sweep warns when J N exceeds the processors).
SweepJobs plan_sweep_jobs(int jobs, int threads, std::size_t points, int budget);

}  // namespace fdem
