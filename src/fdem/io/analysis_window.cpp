#include "fdem/io/analysis_window.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace fdem {

long long default_window_periods(double duration, std::optional<double> fundamental) {
  if (!fundamental || !(*fundamental > 0) || !(duration > 0)) return 0;
  const double periods = duration * *fundamental;
  // 1e-9 of a period of slack: a duration of exactly 2 K periods, written
  // in decimal, may fall an ulp short of it.
  const auto second_half = static_cast<long long>(std::floor(0.5 * periods + 1e-9));
  if (second_half >= 1) return second_half;
  return static_cast<long long>(std::floor(periods + 1e-9));
}

std::array<double, 2> default_analysis_window(double duration, std::optional<double> fundamental) {
  const long long k = default_window_periods(duration, fundamental);
  if (k < 1) return {0.0, duration};
  // To 12 digits: D - K T in binary is 1.9999999999999998e-05 where the
  // decimal is 2e-05; 12 digits move t0 by under 1e-12 of itself, far inside
  // the window's edge tolerance of 1e-9 of a sample (sample_window.hpp).
  const double start = std::max(0.0, duration - double(k) / *fundamental);
  char text[32];
  std::snprintf(text, sizeof text, "%.12g", start);
  return {std::strtod(text, nullptr), duration};
}

}  // namespace fdem
