#include "fdem/probe/snapshot_schedule.hpp"

#include <algorithm>
#include <cmath>

#include "fdem/spectral/sample_window.hpp"

namespace fdem {

// As n dt only grows with k, the snapshots are the k of one range [first k
// with n dt >= t0, first k with n >= steps or n dt >= t1), each end found
// from its quotient and settled by due()'s own comparisons.
std::size_t snapshot_count(std::size_t steps, std::size_t every, double dt,
                           const std::array<double, 2>& window) {
  const auto time = [&](std::size_t k) { return double(k * every) * dt; };
  const std::size_t end = (steps + every - 1) / every;  // the first k with k every >= steps
  const auto first_at = [&](double t) {                 // the first k <= end with time(k) >= t
    const double guess = std::ceil(t / (double(every) * dt));
    std::size_t k = guess < double(end) ? std::size_t(std::max(guess, 0.0)) : end;
    while (k > 0 && time(k - 1) >= t) --k;
    while (k < end && time(k) < t) ++k;
    return k;
  };
  const std::size_t first = first_at(window[0]), last = first_at(window[1]);
  return last > first ? last - first : 0;
}

std::size_t first_step_at(double t, double dt) {
  const double edge = t - time_tolerance(t, dt);
  if (edge <= 0) return 0;
  auto n = std::size_t(std::ceil(edge / dt));  // then settled by the comparison itself
  while (n > 0 && double(n - 1) * dt >= edge) --n;
  while (double(n) * dt < edge) ++n;
  return n;
}

SnapshotSchedule SnapshotSchedule::every_steps(std::size_t every,
                                               const std::array<double, 2>& window) {
  SnapshotSchedule s;
  s.every_ = every;
  s.window_ = window;
  return s;
}

SnapshotSchedule SnapshotSchedule::at_times(std::vector<double> times) {
  SnapshotSchedule s;
  s.times_ = std::move(times);
  return s;
}

SnapshotSchedule SnapshotSchedule::periodic(double period, const std::array<double, 2>& window) {
  SnapshotSchedule s;
  s.period_ = period;
  s.window_ = window;
  return s;
}

double SnapshotSchedule::requested(std::size_t k) const {
  return period_ > 0 ? window_[0] + double(k) * period_ : times_[k];
}

std::size_t SnapshotSchedule::requested_count(double dt) const {
  if (every_ > 0) return 0;
  if (period_ <= 0) return times_.size();
  // The first k with t_k >= t1 - tol: from the quotient, then settled.
  const double edge = window_[1] - time_tolerance(window_[1], dt);
  std::size_t k = std::size_t(std::max(std::ceil((edge - window_[0]) / period_), 0.0));
  while (k > 0 && requested(k - 1) >= edge) --k;
  while (requested(k) < edge) ++k;
  return k;
}

bool SnapshotSchedule::due(std::size_t step, double dt, std::size_t written) const {
  if (every_ > 0) {
    const double t = double(step) * dt;
    return step % every_ == 0 && t >= window_[0] && t < window_[1];
  }
  return written < requested_count(dt) && step >= first_step_at(requested(written), dt);
}

std::size_t SnapshotSchedule::count(std::size_t steps, double dt) const {
  if (every_ > 0) return snapshot_count(steps, every_, dt, window_);
  // first_step_at(t_k) grows with k: the first k past the last step, by bisection.
  std::size_t lo = 0, hi = requested_count(dt);
  while (lo < hi) {
    const std::size_t mid = lo + (hi - lo) / 2;
    if (first_step_at(requested(mid), dt) < steps)
      lo = mid + 1;
    else
      hi = mid;
  }
  return lo;
}

}  // namespace fdem
