#pragma once
/// \file The measures of nonlinearity that nonlinear ultrasonics reports,
/// from the amplitude spectrum of one signal over the analysis window.
#include <optional>
#include <span>
#include <vector>

#include "fdem/spectral/amplitude_spectrum.hpp"

namespace fdem {

/// The measures of one signal at fundamental f (A_k = A(k f), harmonics()).
struct NonlinearityMeasures {
  /// beta' = A_2 / A_1^2, the relative nonlinearity parameter [1 / unit of
  /// the signal] (Jhang, Int. J. Precis. Eng. Manuf. 10 (2009) 123, eq. 9:
  /// the acoustic beta without the factors of wavenumber and distance, so it
  /// compares states of one specimen measured alike). NaN where A_1 = 0.
  double beta_prime = 0;
  /// The window mean sum w_n x_n / sum w_n, signed [unit of the signal]: the
  /// DC component (a crack that claps rectifies, Solodov 1998).
  double dc = 0;
  /// A(f / 2), the subharmonic, and A(f / 2) / A_1 (NaN where A_1 = 0).
  double subharmonic = 0, subharmonic_ratio = 0;
  /// With a modulation frequency f_m (two-tone drives): A(f - k f_m) and
  /// A(f + k f_m), k = 1..3, NaN where the frequency is below 0 or above the
  /// Nyquist frequency; and the modulation index
  ///   M = (A(f - f_m) + A(f + f_m)) / A_1
  /// (Donskoy & Sutin, J. Intell. Mater. Syst. Struct. 9 (1998) 765).
  std::vector<double> sidebands_lower, sidebands_upper;
  std::optional<double> modulation_index;
};

/// The acoustic nonlinearity parameter beta of a plane longitudinal wave
/// that has travelled `distance` x [m] at wavenumber k [1/m], from the
/// velocity amplitudes V_1 = A(f) and V_2 = A(2 f) [m/s] at fundamental f
/// [Hz]. The second-order solution of the 1D wave equation with quadratic
/// nonlinearity grows the second harmonic of displacement as
///   U_2 = beta k^2 x U_1^2 / 8
/// (Jhang 2009, eq. 7; Cantrell, Proc. R. Soc. Lond. A 2004), and a
/// harmonic of displacement U_n at n f has velocity V_n = 2 pi n f U_n, so
///   beta = 8 U_2 / (k^2 x U_1^2) = 4 (2 pi f) V_2 / (k^2 x V_1^2).
/// Dimensionless; NaN where V_1, k or x is 0.
double acoustic_beta(double v1, double v2, double fundamental, double wavenumber, double distance);

/// The measures of `spectrum` at fundamental f [Hz] (0 < f/2, and
/// `harmonics` = [A_1, A_2, ...] from spectrum.harmonics(f, n >= 2)), with
/// sidebands when `modulation` f_m [Hz] > 0 is given.
NonlinearityMeasures nonlinearity_measures(const AmplitudeSpectrum& spectrum, double fundamental,
                                           std::span<const double> harmonics,
                                           std::optional<double> modulation);

}  // namespace fdem
