#include "fdem/spectral/nonlinearity_measures.hpp"

#include <limits>
#include <numbers>

namespace fdem {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// A(f), or NaN outside [0, Nyquist].
double amplitude_or_nan(const AmplitudeSpectrum& s, double f) {
  return f >= 0 && f <= s.nyquist() ? s.amplitude_at(f) : kNaN;
}

double ratio(double a, double b) { return b != 0 ? a / b : kNaN; }

}  // namespace

double acoustic_beta(double v1, double v2, double f, double k, double x) {
  const double omega = 2.0 * std::numbers::pi * f;
  return ratio(4.0 * omega * v2, k * k * x * v1 * v1);
}

NonlinearityMeasures nonlinearity_measures(const AmplitudeSpectrum& spectrum, double f,
                                           std::span<const double> harmonics,
                                           std::optional<double> modulation) {
  NonlinearityMeasures m;
  const double a1 = harmonics.empty() ? 0.0 : harmonics[0];
  const double a2 = harmonics.size() > 1 ? harmonics[1] : kNaN;
  m.beta_prime = ratio(a2, a1 * a1);
  m.dc = spectrum.mean();
  m.subharmonic = spectrum.amplitude_at(0.5 * f);
  m.subharmonic_ratio = ratio(m.subharmonic, a1);
  if (modulation && *modulation > 0) {
    for (int k = 1; k <= 3; ++k) {
      m.sidebands_lower.push_back(amplitude_or_nan(spectrum, f - k * *modulation));
      m.sidebands_upper.push_back(amplitude_or_nan(spectrum, f + k * *modulation));
    }
    m.modulation_index = ratio(m.sidebands_lower[0] + m.sidebands_upper[0], a1);
  }
  return m;
}

}  // namespace fdem
