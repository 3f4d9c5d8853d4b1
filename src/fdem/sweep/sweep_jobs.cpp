#include "fdem/sweep/sweep_jobs.hpp"

#include <algorithm>

namespace fdem {

SweepJobs plan_sweep_jobs(int jobs, int threads, std::size_t points, int budget) {
  const int t = std::max(budget, 1);
  const int p = int(std::clamp<std::size_t>(points, 1, std::size_t(t)));  // min(T, P) >= 1
  SweepJobs plan;
  plan.jobs = jobs > 0 ? jobs : threads > 0 ? std::clamp(t / threads, 1, p) : p;
  plan.threads = threads > 0 ? threads : std::max(t / plan.jobs, 1);
  return plan;
}

}  // namespace fdem
