#include "fdem/spectral/sample_window.hpp"

#include <cmath>
#include <limits>

#include "fdem/core/error.hpp"
#include "fdem/core/short_number.hpp"

namespace fdem {

namespace {

std::string seconds(double t) { return seconds_text(t, 12); }

}  // namespace

double time_tolerance(double t, double dt) {
  return 1e-9 * dt + 4 * std::numeric_limits<double>::epsilon() * std::abs(t);
}

bool in_window(double t, const std::array<double, 2>& window, double dt) {
  return t >= window[0] - time_tolerance(window[0], dt) &&
         t < window[1] - time_tolerance(window[1], dt);
}

std::array<long long, 2> grid_window(double t_first, double dt,
                                     const std::array<double, 2>& window) {
  // The first grid index with t_i >= edge - tol is ceil((edge - tol - t_first) / dt),
  // for both edges: i0 from t0 (the first in), i1 from t1 (the first out).
  std::array<long long, 2> range{};
  for (int e = 0; e < 2; ++e)
    range[e] = static_cast<long long>(
        std::ceil((window[e] - time_tolerance(window[e], dt) - t_first) / dt));
  return range;
}

double sample_spacing(std::span<const double> t) {
  const std::size_t n = t.size();
  if (n < 2) throw InputError("spectrum: needs at least 2 samples, got " + std::to_string(n));
  const double dt = (t[n - 1] - t[0]) / double(n - 1);
  if (!(dt > 0)) throw InputError("spectrum: sample times do not increase");
  for (std::size_t i = 0; i < n; ++i)
    if (std::abs(t[i] - (t[0] + double(i) * dt)) > time_tolerance(t[i], dt))
      throw InputError("spectrum: samples are not uniformly spaced: t[" + std::to_string(i) +
                       "] = " + seconds(t[i]) + ", expected t[0] + i dt = " +
                       seconds(t[0] + double(i) * dt) + " to 1e-9 dt (dt = " + seconds(dt) + ")");
  return dt;
}

SampleRange select_window(std::span<const double> t, const std::array<double, 2>& window) {
  const double dt = sample_spacing(t);
  const auto [i0, i1] = grid_window(t[0], dt, window);
  const std::string span = "[" + seconds(window[0]) + ", " + seconds(window[1]) + ")";
  if (i0 < 0 || i1 > static_cast<long long>(t.size()))
    throw InputError("spectrum: the window " + span + " is not covered by the samples, from " +
                     seconds(t[0]) + " to " + seconds(t.back()) + " every " + seconds(dt));
  if (i1 - i0 < 2)
    throw InputError("spectrum: the window " + span + " holds " + std::to_string(i1 - i0) +
                     " samples at dt = " + seconds(dt) + "; at least 2 are needed");
  return {std::size_t(i0), std::size_t(i1 - i0), dt};
}

}  // namespace fdem
