#pragma once
/// \file Elastic constants of the 2D model, derived from E, nu and the
/// plane assumption (SPEC 1.2), and the viscosities of the viscous stress.
#include <algorithm>
#include <optional>

namespace fdem {

/// The constants every element law uses.
struct ElasticConstants {
  double density = 0;  ///< rho [kg/m^3]
  double mu = 0;       ///< shear modulus E / (2 (1 + nu)) [Pa]
  double lambda = 0;   ///< lambda_f: lambda (plane strain) or E nu / (1 - nu^2) (plane stress) [Pa]
  /// eta_b and eta_s of the viscous stress
  ///   sigma_v = eta_b (tr D / 2) I + eta_s dev D,  dev D = D - (tr D / 2) I
  /// (docs/physics.md); equal, it is eta D and is evaluated as such [Pa s].
  double bulk_viscosity = 0;
  double shear_viscosity = 0;  ///< eta_s [Pa s]

  /// P-wave modulus lambda_f + 2 mu [Pa]: E / (1 - nu^2) in plane stress,
  /// E (1 - nu) / ((1 + nu)(1 - 2 nu)) in plane strain (SPEC 4).
  double p_modulus() const { return lambda + 2.0 * mu; }
  /// P-wave speed sqrt((lambda_f + 2 mu) / rho) [m/s].
  double p_wave_speed() const;
  /// Whether sigma_v is eta D (eta_b = eta_s): the kernels then keep the
  /// arithmetic of eta D, so such runs are bit for bit those of eta D.
  bool isotropic_viscosity() const { return bulk_viscosity == shear_viscosity; }
  /// The viscosity of the stable-step estimate [Pa s]: max(eta_b, eta_s),
  /// eta for eta D. In the eigenbasis of the 2D strain (volumetric,
  /// deviatoric) the viscous moduli are eta_b and eta_s, as 2 (lambda_f + mu)
  /// and 2 mu are the elastic ones, so the viscous matrix C of the split is
  /// at most that of eta D with eta = max(eta_b, eta_s), and a step stable
  /// for that eta D is stable for the split (stable_step.hpp). Not the
  /// P-wave viscosity (eta_b + eta_s) / 2: an element mode that is purely
  /// volumetric or deviatoric meets the larger one alone.
  double stable_step_viscosity() const { return std::max(bulk_viscosity, shear_viscosity); }
};

/// The 2D reduction of the 3D body (SPEC 1.2).
enum class Plane { stress, strain };

/// An isotropic elastic material with Kelvin-Voigt damping.
struct IsotropicMaterial {
  double density = 0;          ///< rho [kg/m^3], > 0
  double youngs_modulus = 0;   ///< E [Pa], > 0
  double poisson_ratio = 0;    ///< nu [-], -1 < nu < 0.5
  double viscous_damping = 0;  ///< eta [Pa s], >= 0
  Plane plane = Plane::stress;
  std::optional<double> bulk_viscosity;   ///< eta_b [Pa s], >= 0; empty: viscous_damping
  std::optional<double> shear_viscosity;  ///< eta_s [Pa s], >= 0; empty: viscous_damping
};

/// Constants of a checked material (density > 0, E > 0, -1 < nu < 0.5).
ElasticConstants elastic_constants(const IsotropicMaterial& material);

}  // namespace fdem
