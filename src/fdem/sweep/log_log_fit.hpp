#pragma once
/// \file The slope of a power law y = c x^b from measured points: the
/// least-squares line through (ln x, ln y) and the 95% confidence interval
/// of its slope (the harmonic growth of a sweep, growth_table.hpp).
#include <array>
#include <cstddef>
#include <optional>
#include <vector>

namespace fdem {

/// A fitted slope.
struct SlopeFit {
  std::optional<double> slope;                ///< b; none with fewer than 2 points
  std::optional<std::array<double, 2>> ci95;  ///< [lo, hi]; none with fewer than 3 points
  std::size_t points = 0;                     ///< the points fitted
};

/// The least-squares slope b of ln y = a + b ln x over the pairs with x and
/// y finite and > 0 (the others have no logarithm and are left out), and its
/// 95% confidence interval b -+ t_{0.975, n-2} s_b, with
///   b = S_xy / S_xx,  s^2 = sum (ln y - a - b ln x)^2 / (n - 2),
///   s_b = sqrt(s^2 / S_xx)
/// (S_xx, S_xy the centred sums of squares and products; Montgomery &
/// Runger, Applied Statistics and Probability for Engineers, sec. 11-5.1,
/// "confidence interval on the slope"). No slope when n < 2 or all x are
/// equal; no interval when n = 2 (no degree of freedom is left for s).
SlopeFit fit_log_log_slope(const std::vector<double>& x, const std::vector<double>& y);

/// t_{0.975, nu}: the 97.5% quantile of Student's t with nu >= 1 degrees of
/// freedom (P(|T| < t) = 0.95), solved by bisection on the exact
/// distribution function of Abramowitz & Stegun 26.7.3-26.7.4.
double student_t_975(std::size_t nu);

}  // namespace fdem
