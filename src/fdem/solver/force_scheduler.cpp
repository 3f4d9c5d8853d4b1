#include "fdem/solver/force_scheduler.hpp"

#include <chrono>

namespace fdem {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

}  // namespace

ForceScheduler::ForceScheduler(BulkForceTerm& bulk, std::vector<ForceTerm*> nodal)
    : bulk_(bulk), nodal_(std::move(nodal)), seconds_(nodal_.size(), 0.0) {}

void ForceScheduler::run(const StepContext& step, NodalState& state, PhaseTimes& phases) {
  bool alongside = true;
  for (const ForceTerm* t : nodal_) alongside = alongside && t->fits_one_thread();
  const auto nodal = [&] {
    for (std::size_t i = 0; i < nodal_.size(); ++i) {
      const auto start = Clock::now();
      nodal_[i]->add_forces(step, state);
      seconds_[i] = seconds_since(start);
    }
  };
  if (!alongside) nodal();
  const auto start = Clock::now();
  if (alongside)
    bulk_.add_forces_alongside(step, state, nodal);
  else
    bulk_.add_forces_alongside(step, state, [] {});
  double bulk = seconds_since(start);
  for (std::size_t i = 0; i < nodal_.size(); ++i) {
    nodal_[i]->add_time(seconds_[i], phases);
    if (alongside) bulk -= seconds_[i];
  }
  if (slowdown_ > 1) {
    const auto wait_start = Clock::now();
    const double wait = (slowdown_ - 1) * bulk;
    while (seconds_since(wait_start) < wait) {
    }
    bulk += seconds_since(wait_start);
  }
  bulk_seconds_ = bulk;
  bulk_.add_time(bulk, phases);
}

}  // namespace fdem
