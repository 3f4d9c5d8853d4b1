#pragma once
/// \file When FieldWriter writes a snapshot: every so many steps inside a
/// window (output.fields_every), or at requested times (output.fields_times,
/// output.fields_period), each at the first step at or after it.
#include <array>
#include <cstddef>
#include <vector>

namespace fdem {

/// The snapshots of steps n = k every (every >= 1) with n < steps and
/// window[0] <= n dt < window[1], in a run of `steps` steps of dt [s].
/// Costs the same for any step count.
std::size_t snapshot_count(std::size_t steps, std::size_t every, double dt,
                           const std::array<double, 2>& window);

/// The first step n with n dt >= t - time_tolerance(t, dt) (t >= 0 [s],
/// dt > 0 [s]): the step of a snapshot asked for at t. Within round-off
/// of a step's time, that step.
std::size_t first_step_at(double t, double dt);

/// Which steps write a snapshot. Either every `every` steps inside a
/// window, or one snapshot for each requested time t_k, at first_step_at(t_k).
class SnapshotSchedule {
 public:
  /// Every `every` >= 1 steps n with window[0] <= n dt < window[1].
  static SnapshotSchedule every_steps(std::size_t every, const std::array<double, 2>& window);
  /// At each of `times` [s], increasing, >= 0.
  static SnapshotSchedule at_times(std::vector<double> times);
  /// At t_k = window[0] + k period [s] for k = 0, 1, ... while
  /// t_k < window[1] - time_tolerance(window[1], dt).
  static SnapshotSchedule periodic(double period, const std::array<double, 2>& window);

  /// Whether step `step` of a run of steps of dt [s] writes a snapshot, when
  /// `written` snapshots were written before it (the schedule's state, so
  /// that a resumed run goes on from its checkpoint's count).
  bool due(std::size_t step, double dt, std::size_t written) const;
  /// The snapshots written in a run of `steps` steps of dt [s]: a requested
  /// time after the last step writes none.
  std::size_t count(std::size_t steps, double dt) const;
  /// The number of requested times (0 for every_steps).
  std::size_t requested_count(double dt) const;
  /// Requested time k < requested_count(dt) [s].
  double requested(std::size_t k) const;

 private:
  std::size_t every_ = 0;           ///< steps, 0: by requested times
  std::array<double, 2> window_{};  ///< [s]
  std::vector<double> times_;       ///< at_times: the requested times [s]
  double period_ = 0;               ///< periodic: [s]
};

}  // namespace fdem
