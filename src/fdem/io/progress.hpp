#pragma once
/// \file The progress line on stderr: simulated time, percentage, ETA.
#include <chrono>
#include <cstddef>

namespace fdem {

/// Redraws one stderr line at most twice a second.
class Progress {
 public:
  /// `total_steps` steps of `dt` [s], from step `first_step` (a resumed
  /// run); `enabled` false prints nothing.
  Progress(std::size_t total_steps, double dt, bool enabled, std::size_t first_step = 0);
  /// Called after step `done` (cheap: looks at the clock every 256 steps).
  void update(std::size_t done);
  /// Ends the line.
  void finish();

 private:
  using Clock = std::chrono::steady_clock;
  std::size_t total_;
  std::size_t first_;  ///< the step this process started at
  double dt_;
  bool enabled_;
  bool drawn_ = false;
  Clock::time_point start_, last_;
};

}  // namespace fdem
