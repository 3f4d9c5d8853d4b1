#pragma once
/// \file The progress line on stderr: simulated time, percentage, ETA.
#include <chrono>
#include <cstddef>

namespace fdem {

/// Redraws one stderr line at most twice a second.
class Progress {
 public:
  /// `total_steps` steps of `dt` [s]; `enabled` false prints nothing.
  Progress(std::size_t total_steps, double dt, bool enabled);
  /// Called after step `done` (cheap: looks at the clock every 256 steps).
  void update(std::size_t done);
  /// Ends the line.
  void finish();

 private:
  using Clock = std::chrono::steady_clock;
  std::size_t total_;
  double dt_;
  bool enabled_;
  bool drawn_ = false;
  Clock::time_point start_, last_;
};

}  // namespace fdem
