#include "fdem/sweep/log_log_fit.hpp"

#include <cmath>
#include <numbers>

namespace fdem {
namespace {

/// A(t | nu) = P(|T| < t) for Student's t with nu degrees of freedom
/// (Abramowitz & Stegun 26.7.3, nu odd; 26.7.4, nu even), theta =
/// atan(t / sqrt(nu)):
///   nu odd:  A = (2/pi) (theta + sin theta (cos theta + (2/3) cos^3 theta
///                 + ... + (2 4 ... (nu-3)) / (1 3 ... (nu-2)) cos^(nu-2) theta)),
///            A = 2 theta / pi for nu = 1;
///   nu even: A = sin theta (1 + (1/2) cos^2 theta + (1 3)/(2 4) cos^4 theta
///                 + ... + (1 3 ... (nu-3)) / (2 4 ... (nu-2)) cos^(nu-2) theta).
/// Each term is the one before times cos^2 theta (j - 1) / j, j the power.
double t_within(double t, std::size_t nu) {
  const double theta = std::atan(t / std::sqrt(double(nu)));
  const double c = std::cos(theta), s = std::sin(theta), c2 = c * c;
  if (nu % 2 == 0) {
    double term = 1.0, sum = 1.0;
    for (std::size_t j = 2; j <= nu - 2; j += 2) {
      term *= c2 * double(j - 1) / double(j);
      sum += term;
    }
    return s * sum;
  }
  if (nu == 1) return 2.0 * theta / std::numbers::pi;
  double term = c, sum = c;
  for (std::size_t j = 3; j <= nu - 2; j += 2) {
    term *= c2 * double(j - 1) / double(j);
    sum += term;
  }
  return 2.0 / std::numbers::pi * (theta + s * sum);
}

}  // namespace

double student_t_975(std::size_t nu) {
  // A(t) rises from 0 at t = 0; t_{0.975, 1} = 12.7 is the largest quantile.
  double lo = 0.0, hi = 64.0;
  for (int i = 0; i < 100 && hi - lo > 1e-13 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (t_within(mid, nu) < 0.95 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

SlopeFit fit_log_log_slope(const std::vector<double>& x, const std::vector<double>& y) {
  std::vector<double> lx, ly;
  for (std::size_t i = 0; i < x.size() && i < y.size(); ++i) {
    if (!(std::isfinite(x[i]) && std::isfinite(y[i]) && x[i] > 0 && y[i] > 0)) continue;
    lx.push_back(std::log(x[i]));
    ly.push_back(std::log(y[i]));
  }
  SlopeFit fit;
  fit.points = lx.size();
  const std::size_t n = lx.size();
  if (n < 2) return fit;
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < n; ++i) {
    mx += lx[i] / double(n);
    my += ly[i] / double(n);
  }
  double sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < n; ++i) {
    sxx += (lx[i] - mx) * (lx[i] - mx);
    sxy += (lx[i] - mx) * (ly[i] - my);
  }
  if (!(sxx > 0)) return fit;  // one abscissa: no line
  const double b = sxy / sxx;
  fit.slope = b;
  if (n < 3) return fit;
  double sse = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double r = ly[i] - my - b * (lx[i] - mx);
    sse += r * r;
  }
  const double half = student_t_975(n - 2) * std::sqrt(sse / double(n - 2) / sxx);
  fit.ci95 = std::array<double, 2>{b - half, b + half};
  return fit;
}

}  // namespace fdem
