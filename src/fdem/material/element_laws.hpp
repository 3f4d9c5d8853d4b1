#pragma once
/// \file The two stress laws of the CST element, written for one element's
/// kinematics so that the force kernel can inline them (SPEC 1.2).
#include <cmath>

#include "fdem/material/elastic_constants.hpp"

namespace fdem {

/// Kinematics of one element, or of a batch of elements when T is a SIMD
/// vector of doubles. H = [u1 - u0, u2 - u0] F0^{-1} is the displacement
/// gradient, formed from displacements so no digits cancel at strains of
/// 1e-8 (SPEC 1.2 precision note); [v1 - v0, v2 - v0] F0^{-1} is its rate
/// dF/dt.
template <class T>
struct KinematicsOf {
  T h00, h01, h10, h11;  ///< H, row-major
  T d00, d01, d10, d11;  ///< dF/dt, row-major [1/s]
};
using Kinematics = KinematicsOf<double>;

/// Symmetric 2D Cauchy stress [Pa], and the viscous power density divided
/// by viscous_power_factor() (below): D:D [1/s^2] for eta D, sigma_v : D
/// [W/m^3] for the split (0 without viscosity).
template <class T>
struct StressOf {
  T xx, yy, xy;
  T dd;
};
using Stress2 = StressOf<double>;

/// Which viscous stress a kernel adds: none (eta_b = eta_s = 0), eta D
/// (eta_b = eta_s, today's arithmetic) or the bulk/shear split.
enum class Viscosity { none, isotropic, split };

/// The viscosity of `c` as a kernel selects it.
inline Viscosity viscosity_of(const ElasticConstants& c) {
  if (!c.isotropic_viscosity()) return Viscosity::split;
  return c.shear_viscosity > 0 ? Viscosity::isotropic : Viscosity::none;
}

/// The factor that turns StressOf::dd into the power density sigma_v : D:
/// eta for eta D (the power is A eta D:D, multiplied in that order as it
/// always was), 1 for the split.
template <Viscosity viscosity>
inline double viscous_power_factor(const ElasticConstants& c) {
  return viscosity == Viscosity::isotropic ? c.shear_viscosity : 1.0;
}

/// Adds the viscous stress of the rate of deformation D = (dxx, dyy, dxy)
/// to `s` and sets s.dd (Munjiza's eta D; the split of issue 17):
///   isotropic: sigma_v = eta D, dd = D:D;
///   split: sigma_v = eta_b (tr D / 2) I + eta_s dev D, dev D =
///     [[q, dxy], [dxy, -q]] with q = (dxx - dyy) / 2, and
///     dd = sigma_v : D = eta_b (tr D)^2 / 2 + eta_s dev D : dev D
///        = 2 (eta_b p^2 + eta_s (q^2 + dxy^2)), p = tr D / 2,
///   written with p and q so that nothing cancels (docs/physics.md).
template <Viscosity viscosity, class T>
inline void add_viscous_stress(StressOf<T>& s, const T& dxx, const T& dyy, const T& dxy,
                               const ElasticConstants& c) {
  if constexpr (viscosity == Viscosity::isotropic) {
    s.dd = dxx * dxx + dyy * dyy + 2.0 * dxy * dxy;
    s.xx += c.shear_viscosity * dxx;
    s.yy += c.shear_viscosity * dyy;
    s.xy += c.shear_viscosity * dxy;
  } else if constexpr (viscosity == Viscosity::split) {
    const T p = 0.5 * (dxx + dyy), q = 0.5 * (dxx - dyy);
    const T mean = c.bulk_viscosity * p;
    s.xx += mean + c.shear_viscosity * q;
    s.yy += mean - c.shear_viscosity * q;
    s.xy += c.shear_viscosity * dxy;
    s.dd = 2.0 * (c.bulk_viscosity * (p * p) + c.shear_viscosity * (q * q + dxy * dxy));
  }
}

/// t - log(1 + t), accurate for small |t|: the direct difference would lose
/// every digit at t = 1e-8, so a Taylor series is used below |t| < 1e-3
/// (truncation error t^6/6 < 2e-19 relative to t^2/2).
inline double t_minus_log1p(double t) {
  if (std::abs(t) < 1e-3) return t * t * (0.5 - t * (1.0 / 3 - t * (0.25 - t * 0.2)));
  return t - std::log1p(t);
}

/// Munjiza / HOSS finite-strain law (SPEC 1.2):
///   T = (2 mu / J) E~ + (lambda_f / 2)(J - 1/J) I + sigma_v(D),
///   E~ = (F F^T - I)/2 = (H + H^T + H H^T)/2,  J = 1 + t,  t = tr H + det H.
/// Nodal forces use the current edge normals.
struct MunjizaLaw {
  static constexpr bool current_normals = true;

  /// J = det F [-].
  template <class T>
  static T jacobian(const KinematicsOf<T>& k) {
    return 1.0 + (k.h00 + k.h11) + (k.h00 * k.h11 - k.h01 * k.h10);
  }

  /// Cauchy stress; with viscosity, adds sigma_v of D = sym(dF/dt F^{-1})
  /// (add_viscous_stress).
  template <Viscosity viscosity, class T>
  static StressOf<T> stress(const KinematicsOf<T>& k, const ElasticConstants& c) {
    const T t = (k.h00 + k.h11) + (k.h00 * k.h11 - k.h01 * k.h10);
    const T inv_j = 1.0 / (1.0 + t);
    const T exx = k.h00 + 0.5 * (k.h00 * k.h00 + k.h01 * k.h01);
    const T eyy = k.h11 + 0.5 * (k.h10 * k.h10 + k.h11 * k.h11);
    const T exy = 0.5 * (k.h01 + k.h10) + 0.5 * (k.h00 * k.h10 + k.h01 * k.h11);
    // (J - 1/J) = (J^2 - 1)/J with J^2 - 1 = t (2 + t): no cancellation.
    const T vol = 0.5 * c.lambda * t * (2.0 + t) * inv_j;
    const T two_mu_j = 2.0 * c.mu * inv_j;
    StressOf<T> s{two_mu_j * exx + vol, two_mu_j * eyy + vol, two_mu_j * exy, T{}};
    if constexpr (viscosity != Viscosity::none) {
      // L = dF/dt F^{-1}, F^{-1} = adj(F)/J, F = I + H.
      const T f00 = (1.0 + k.h11) * inv_j, f01 = -k.h01 * inv_j;
      const T f10 = -k.h10 * inv_j, f11 = (1.0 + k.h00) * inv_j;
      const T lxx = k.d00 * f00 + k.d01 * f10;
      const T lyy = k.d10 * f01 + k.d11 * f11;
      const T lxy = 0.5 * (k.d00 * f01 + k.d01 * f11 + k.d10 * f00 + k.d11 * f10);
      add_viscous_stress<viscosity>(s, lxx, lyy, lxy, c);
    }
    return s;
  }

  /// Strain energy per reference area [J/m^2] of the hyperelastic potential
  /// whose Kirchhoff stress is J T (without eta D):
  ///   W = mu/2 (tr C - 2) - mu ln J + lambda_f/4 (J^2 - 1) - lambda_f/2 ln J,
  /// which gives J T = mu (b - I) + lambda_f/2 (J^2 - 1) I (derivation in
  /// docs/physics.md). Written with H and t so that no digits cancel:
  ///   W = mu (g - det H) + mu/2 |H|^2 + lambda_f/2 g + lambda_f/4 t^2,
  ///   g = t - ln(1 + t).
  static double energy_density(const Kinematics& k, const ElasticConstants& c) {
    const double det_h = k.h00 * k.h11 - k.h01 * k.h10;
    const double t = (k.h00 + k.h11) + det_h;
    const double g = t_minus_log1p(t);
    const double h2 = k.h00 * k.h00 + k.h01 * k.h01 + k.h10 * k.h10 + k.h11 * k.h11;
    return c.mu * (g - det_h) + 0.5 * c.mu * h2 + 0.5 * c.lambda * g + 0.25 * c.lambda * t * t;
  }
};

/// Linear small-strain law (SPEC 1.2 option): T = 2 mu eps + lambda_f tr(eps) I
/// + sigma_v(D) with eps = sym(H) and D = sym(dF/dt). Forces use the reference
/// normals, so the model is exactly linear.
struct LinearLaw {
  static constexpr bool current_normals = false;

  template <class T>
  static T jacobian(const KinematicsOf<T>& k) {
    return 1.0 + (k.h00 + k.h11) + (k.h00 * k.h11 - k.h01 * k.h10);
  }

  /// Hooke stress; with viscosity, adds sigma_v (add_viscous_stress).
  template <Viscosity viscosity, class T>
  static StressOf<T> stress(const KinematicsOf<T>& k, const ElasticConstants& c) {
    const T exy = 0.5 * (k.h01 + k.h10);
    const T vol = c.lambda * (k.h00 + k.h11);
    StressOf<T> s{2.0 * c.mu * k.h00 + vol, 2.0 * c.mu * k.h11 + vol, 2.0 * c.mu * exy, T{}};
    if constexpr (viscosity != Viscosity::none) {
      const T dxy = 0.5 * (k.d01 + k.d10);
      add_viscous_stress<viscosity>(s, k.d00, k.d11, dxy, c);
    }
    return s;
  }

  /// W = mu eps:eps + lambda_f/2 (tr eps)^2 [J/m^2].
  static double energy_density(const Kinematics& k, const ElasticConstants& c) {
    const double exy = 0.5 * (k.h01 + k.h10);
    const double tr = k.h00 + k.h11;
    return c.mu * (k.h00 * k.h00 + k.h11 * k.h11 + 2.0 * exy * exy) + 0.5 * c.lambda * tr * tr;
  }
};

}  // namespace fdem
