#pragma once
/// \file Which samples of a uniformly sampled signal belong to an analysis
/// window, and the sample spacing, read from the sample times.
#include <array>
#include <cstddef>
#include <span>

namespace fdem {

/// The round-off allowed on a sample time t [s] of spacing dt [s]:
/// 1e-9 dt + 4 eps |t|, eps the machine epsilon. The second term, a few ulps
/// of t, exceeds the first only past about 1e6 samples (t > 1e6 dt), where
/// the round-off of t = n dt itself is larger than 1e-9 dt.
double time_tolerance(double t, double dt);

/// Whether the sample at time t [s], of a signal sampled every dt [s],
/// belongs to window = [t0, t1] [s]. The window is half-open:
///   t0 - tol(t0) <= t < t1 - tol(t1),  tol = time_tolerance(., dt),
/// so that a window of whole periods T = t1 - t0 sampled at dt from t0 holds
/// exactly T / dt samples, and a sample within round-off of an edge counts as
/// on it (in at t0, out at t1).
bool in_window(double t, const std::array<double, 2>& window, double dt);

/// The indices [i0, i1) of the points t_i = t_first + i dt of an unbounded
/// uniform grid that belong to `window`, as in_window decides; i0 < 0 when
/// the window starts before t_first.
std::array<long long, 2> grid_window(double t_first, double dt,
                                     const std::array<double, 2>& window);

/// The samples of a record that belong to a window.
struct SampleRange {
  std::size_t begin = 0;  ///< index of the first sample in the window
  std::size_t count = 0;  ///< samples in the window, >= 2
  double dt = 0;          ///< sample spacing [s]
};

/// The sample spacing of times t [s]: (t_last - t_first) / (N - 1), after
/// checking that every t_i is within time_tolerance of t_first + i dt.
/// Throws InputError for fewer than 2 samples or non-uniform times.
double sample_spacing(std::span<const double> t);

/// The samples of times t [s] (uniform, as sample_spacing checks) that
/// belong to `window`. Throws InputError when the record does not cover the
/// window (a grid point of the window before the first or after the last
/// sample) or when the window holds fewer than 2 samples.
SampleRange select_window(std::span<const double> t, const std::array<double, 2>& window);

}  // namespace fdem
